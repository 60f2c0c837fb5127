// Types for the JavaScript type check (jsconfig.site.json): site/app.js imports
// './pkg/hypercam_web.js', which `npm run build` writes into dist/pkg/ with wasm-bindgen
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
  numbers(): string;
  on_change(f: (canonical: string) => void): void;
  notice(): string;
  /** The parse error, if any (the state is then left as it is). */
  set(state: string): string | undefined;
  test_panic(): void;
  has_panicked(): boolean;
  panic_message(): string | undefined;
  destroy(): void;
  set_reduced_motion(on: boolean): void;
  lessons(): string;
}

export interface InitOutput {
  readonly memory: WebAssembly.Memory;
}

export type InitInput = RequestInfo | URL | Response | BufferSource | WebAssembly.Module;

/** Loads and instantiates hypercam_web_bg.wasm (beside the glue, by default). */
export default function init(
  module_or_path?: { module_or_path: InitInput | Promise<InitInput> } | InitInput | Promise<InitInput>,
): Promise<InitOutput>;
