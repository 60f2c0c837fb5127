// @ts-check
// The site's own statement of the conventions (dist/conventions.html, which the page's
// conventions view links to) from docs/conventions.md: one document for the repository's
// readers and the page's, on the page's own origin (no network, also on a laptop offline).
//
// A small Markdown reader for what our docs use, not a general one: headings, paragraphs,
// bullet lists (continued by indented lines), pipe tables, `code`, **bold**, [links](…) and
// HTML comments (left out). A link to another Markdown file of the repository is not on the
// site, so it is written as its text.

/** @param {string} s */
const escape = (s) => s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

/** Inline Markdown of one line of text. @param {string} text */
export function inline(text) {
  // Code spans first: nothing inside them is Markdown.
  return text.split(/(`[^`]*`)/).map((part) => {
    if (part.startsWith('`') && part.endsWith('`') && part.length >= 2) return `<code>${escape(part.slice(1, -1))}</code>`;
    return escape(part)
      .replace(/\*\*([^*]+)\*\*/g, '<strong>$1</strong>')
      .replace(/\[([^\]]+)\]\(([^)\s]+)\)/g, (_, label, href) => /\.md(#.*)?$/.test(href) || href.startsWith('../') ? label : `<a href="${href}">${label}</a>`);
  }).join('');
}

/** The cells of a table row. @param {string} line */
const cells = (line) => line.trim().replace(/^\|/, '').replace(/\|$/, '').split('|').map((c) => c.trim());

/**
 * The HTML body of `markdown`.
 * @param {string} markdown
 */
export function toHtml(markdown) {
  const lines = markdown.replace(/<!--[\s\S]*?-->/g, '').split('\n');
  /** @type {string[]} */
  const out = [];
  let i = 0;
  while (i < lines.length) {
    const line = lines[i];
    if (!line.trim()) { i++; continue; }
    const heading = /^(#{1,6})\s+(.*)$/.exec(line);
    if (heading) {
      const level = heading[1].length;
      out.push(`<h${level}>${inline(heading[2])}</h${level}>`);
      i++;
    } else if (line.trim().startsWith('|')) {
      const rows = [];
      while (i < lines.length && lines[i].trim().startsWith('|')) rows.push(lines[i++]);
      const [head, , ...body] = rows;
      out.push('<table><thead><tr>' + cells(head).map((c) => `<th>${inline(c)}</th>`).join('') + '</tr></thead><tbody>');
      for (const r of body) out.push('<tr>' + cells(r).map((c) => `<td>${inline(c)}</td>`).join('') + '</tr>');
      out.push('</tbody></table>');
    } else if (/^[-*]\s/.test(line)) {
      out.push('<ul>');
      while (i < lines.length && /^[-*]\s/.test(lines[i])) {
        let item = lines[i++].replace(/^[-*]\s+/, '');
        while (i < lines.length && /^\s+\S/.test(lines[i]) && !/^\s*[-*]\s/.test(lines[i])) item += ' ' + lines[i++].trim();
        out.push(`<li>${inline(item)}</li>`);
      }
      out.push('</ul>');
    } else {
      let para = line.trim();
      i++;
      while (i < lines.length && lines[i].trim() && !/^(#|\||[-*]\s)/.test(lines[i].trim())) para += ' ' + lines[i++].trim();
      out.push(`<p>${inline(para)}</p>`);
    }
  }
  return out.join('\n');
}

/**
 * A whole page: `markdown` with a title, in the site's look (light and dark), its styles inline.
 * @param {string} markdown
 * @param {string} title
 */
export function page(markdown, title) {
  return `<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>${escape(title)}</title>
<link rel="icon" href="favicon.svg">
<style>
:root { color-scheme: light dark; font: 16px/1.5 system-ui, sans-serif; }
body { max-width: 70rem; margin: 2rem auto; padding: 0 1rem; }
code { font-family: ui-monospace, monospace; font-size: 0.92em; }
table { border-collapse: collapse; font-size: 0.9rem; display: block; overflow-x: auto; }
th, td { border: 1px solid #8888; padding: 0.25rem 0.5rem; text-align: left; vertical-align: top; }
th { background: #8882; }
</style>
</head>
<body>
<p><a href="index.html">← Hypercam</a></p>
${toHtml(markdown)}
</body>
</html>
`;
}
