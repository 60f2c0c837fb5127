// The init() every wasm-bindgen --target web glue exports (types/pkg/hypercam_web.d.ts and
// hypercam_picture.d.ts declare theirs with it).

export interface InitOutput {
  readonly memory: WebAssembly.Memory;
}

export type InitInput = RequestInfo | URL | Response | BufferSource | WebAssembly.Module;

/** Loads and instantiates the module's wasm: from `module_or_path`, else beside the glue. */
export type Init = (
  module_or_path?: { module_or_path: InitInput | Promise<InitInput> } | InitInput | Promise<InitInput>,
) => Promise<InitOutput>;
