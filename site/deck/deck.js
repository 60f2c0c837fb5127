// @ts-check
// The example deck's start: ?app=URL points its iframes at another Hypercam, then reveal.js
// starts with the Hypercam plugin. (A file of its own, not inline: the deck runs under a
// Content-Security-Policy without 'unsafe-inline'.)
// From file:// (dist/ copied to a stick, opened with no server) the served app cannot run: the
// deck embeds the single file ../hypercam.html instead (the build writes it next to index.html).
(function () {
  if (location.protocol !== 'file:' || new URLSearchParams(location.search).has('app')) return;
  for (const iframe of document.querySelectorAll('iframe[data-hypercam]')) {
    const src = iframe.getAttribute('data-src');
    if (src && src.startsWith('../index.html#')) iframe.setAttribute('data-src', '../hypercam.html' + src.slice('../index.html'.length));
  }
})();
// ?app=URL: the folder of the Hypercam to embed (default: the one this deck came with).
// Only http(s) URLs; the iframes' hashes (the states) stay as they are.
(function () {
  const app = new URLSearchParams(location.search).get('app');
  if (!app) return;
  let base;
  try {
    base = new URL(app, location.href);
  } catch (e) {
    return console.warn('hypercam deck: ?app= is not a URL: ' + app);
  }
  if (base.protocol !== 'http:' && base.protocol !== 'https:') return console.warn('hypercam deck: ?app= must be http(s)');
  for (const iframe of document.querySelectorAll('iframe[data-hypercam]')) {
    const src = iframe.getAttribute('data-src');
    iframe.setAttribute('data-src', new URL('index.html', base).href + src.slice(src.indexOf('#')));
  }
})();
// reveal.js also takes its options from the query string (e.g. ?preloadIframes=true).
Reveal.initialize({
  hash: true,
  width: 960,
  height: 540,
  // reveal blurs an iframe that has the focus in the first second after it loaded, against
  // embeds that grab it: Hypercam never takes it itself, so that would only undo a click.
  preventIframeAutoFocus: false,
  plugins: [HypercamReveal],
});
