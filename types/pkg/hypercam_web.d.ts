// Types for the JavaScript type check (jsconfig.site.json): site/app/host.js imports
// '../pkg/hypercam_web.js', which `npm run build` writes into dist/pkg/ with wasm-bindgen
// (--target web, --no-typescript). This is what wasm-bindgen would declare for
// web/src/web_entry.rs (`WebHandle`), less the wasm's internal exports: keep it in step with
// that file (wasm-bindgen without --no-typescript writes the full one, to compare with).
// jsconfig.site.json's rootDirs put types/ beside site/, so the import finds it.

export class WebHandle {
  constructor();
  /** wasm-bindgen's destructor: frees the handle's memory. */
  free(): void;
  /** Starts the app on `canvas` from the state string `initial` (the URL hash). */
  start(canvas: HTMLCanvasElement, initial: string): Promise<void>;
  frames(): number;
  state(): string;
  canonical(): string;
  layout(): string;
  /** How the last frame showed the controls: 'open', 'closed' or 'none' (undefined before the first frame). */
  panel_mode(): string | undefined;
  /** The last frame's lesson (its lesson= name), undefined for the free camera. */
  lesson(): string | undefined;
  /** The last frame's exercise, its own keys printed (ex=quat&seed=3…), undefined without one. */
  exercise(): string | undefined;
  /** Turns the camera one step as its keys do: 'left', 'right', 'up', 'down', 'roll-left', 'roll-right'; throws for another name. */
  turn(name: string): void;
  /** The page showed the exercise's answer (or marked it right): the controls and numbers come back. */
  reveal_exercise(): void;
  /** The canonical state to share as a link: without panel=. */
  link_state(): string;
  /** The canonical state for an embed: with panel=none. */
  embed_state(): string;
  /** The corner (CSS px) the page's link covers at the top right with panel=none; throws for a bad size. */
  set_corner(width: number, height: number): void;
  numbers(): string;
  /** Told the canonical state during the pass that changed it (touch no handle method there). */
  on_change(f: (canonical: string) => void): void;
  /** Told 'save-picture' or 'share' after a frame in which the user asked for it. */
  on_action(f: (name: string) => void): void;
  /** Hands over the conventions module's snippet(state, name) and which(q, beside). */
  set_conventions(snippet: (state: string, name: string) => string[], which: (q: string, beside: string) => string[]): void;
  /** Called after each frame (a microtask after its pass): any method of the handle may be called. */
  on_frame(f: () => void): void;
  /** Called with the message when the app panics (from the panic hook: call no handle method before the task ends). */
  on_panic(f: (message: string) => void): void;
  notice(): string;
  /** Parses and queues a state; the parse error, if any (the state is then left as it is). */
  set(state: string): string | undefined;
  test_panic(): void;
  destroy(): void;
  set_reduced_motion(on: boolean): void;
  lessons(): string;
}

/** The demo's font (TrueType bytes, a copy), for the picture module's install_font. */
export function font(): Uint8Array;

export type { InitInput, InitOutput } from './init.js';

/** Loads and instantiates hypercam_web_bg.wasm (beside the glue, by default). */
declare const init: import('./init.js').Init;
export default init;
