// @ts-check
// A wasm module the page loads on first use (the picture module, decision 79; the exercise
// module, decision 84; the conventions module, decision 87): fetched and instantiated at most
// once, and a failed load tried again at the next use.

/**
 * The loader of a module: `load` (which imports the glue and runs its init()) the first time,
 * the same Promise after that, unless it failed.
 * @template T
 * @param {() => Promise<T>} load
 * @returns {() => Promise<T>}
 */
export function loadOnce(load) {
  /** @type {Promise<T> | null} */
  let loading = null;
  return () => {
    if (!loading) {
      const attempt = load();
      attempt.catch(() => {
        if (loading === attempt) loading = null;
      });
      loading = attempt;
    }
    return loading;
  };
}

/**
 * The loader of a wasm-bindgen module (`--target web`): its glue imported by `glue`, its wasm
 * instantiated (the glue's default export), then `ready(m)` (a module's own setup, and its
 * controller keeping it), at most once as `loadOnce` does.
 * @template {{ default: (input?: any) => Promise<any> }} M
 * @param {() => Promise<M>} glue
 * @param {(m: M) => void} ready
 * @returns {() => Promise<M>}
 */
export function loadWasm(glue, ready) {
  return loadOnce(async () => {
    const m = await glue();
    await m.default();
    ready(m);
    return m;
  });
}
