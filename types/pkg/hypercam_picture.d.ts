// Types for the JavaScript type check (jsconfig.site.json): site/app/picture.js imports
// '../pkg/hypercam_picture.js' on first use, which `npm run build` writes into dist/pkg/ with
// wasm-bindgen (--target web, --no-typescript) from web/picture/ (the picture module). This
// is what wasm-bindgen would declare for web/picture/src/bindings.rs, less the wasm's internal
// exports: keep it in step with that file.

/** The PNG of the state `canonical` with its exercise's `card` ('' without one; the exercise module's pose().card): the bytes `hypercam render` writes; throws the reason for bad arguments. */
export function png(canonical: string, card: string, width: number, height: number, scale: number | undefined): Uint8Array;
/** Installs the demo's font (the app module's `font()`), which this module does not carry; throws for other bytes. */
export function install_font(bytes: Uint8Array): void;
/** The QR code of text: side x side modules, 1 dark; throws when no QR code holds it. */
export function qr(text: string): Uint8Array;

export type { InitInput, InitOutput } from './init.js';

/** Loads and instantiates hypercam_picture_bg.wasm (beside the glue, by default). */
declare const init: import('./init.js').Init;
export default init;
