// Types for the JavaScript type check (jsconfig.site.json): site/app/conventions.js imports
// '../pkg/hypercam_conventions.js' when the conventions view first shows code, which `npm run
// build` writes into dist/pkg/ with wasm-bindgen (--target web, --no-typescript) from
// web/conventions/ (the conventions module). This is what wasm-bindgen would declare for
// web/conventions/src/bindings.rs, less the wasm's internal exports: keep it in step with that file.

/** The code that builds the camera of the state in the system `name` and prints it: [language, code]; throws the reason. */
export function snippet(state: string, name: string): string[];
/** The answer to "Which convention is this?" for a pasted quaternion and what was pasted beside it, in sentences. */
export function which(q: string, beside: string): string[];

export type { InitInput, InitOutput } from './init.js';

/** Loads and instantiates hypercam_conventions_bg.wasm (beside the glue, by default). */
declare const init: import('./init.js').Init;
export default init;
