// @ts-check
// The state string as the page reads it (the app parses it; these only pick it apart): its
// lesson, the state to share and to embed, and the page's address with a state as its hash.

/**
 * The lesson a canonical state names (`lesson=euler` → `euler`), null for the free camera.
 * @param {string} canonical
 * @returns {string | null}
 */
export function lessonName(canonical) {
  return (/(?:^|&)lesson=([a-z]+)/.exec(canonical) || [])[1] || null;
}

/**
 * The state without its `panel=` key (what a student or a new tab should open: the app's
 * own choice of panel for their screen), and the same with `panel=none` (for a slide).
 * @param {string} canonical
 */
export function shareStates(canonical) {
  const rest = canonical.split('&').filter((kv) => kv !== '' && !kv.startsWith('panel='));
  return { full: rest.join('&'), embed: [...rest, 'panel=none'].join('&') };
}

/**
 * The page's address with `state` as its hash (the state's own characters, percent-encoded
 * only where a URL needs it, as the page writes its hash).
 * @param {string} state
 * @param {string} [href] the page's address (location.href)
 */
export function stateUrl(state, href = location.href) {
  const url = new URL(href);
  url.hash = state === '' ? '' : encodeURI(state);
  return url.href;
}
