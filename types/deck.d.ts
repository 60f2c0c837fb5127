// Types for the JavaScript type check (jsconfig.site.json): the globals the example deck's
// classic scripts share (window properties). reveal.js ships its own types; the plugin is
// site/hypercam-reveal.js.

declare var Reveal: typeof import('reveal.js').default;
declare var HypercamReveal: import('reveal.js').RevealPluginFactory;
