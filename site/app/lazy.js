// @ts-check
// A wasm module the page loads on first use (the picture module, decision 79; the exercise
// module, decision 84): fetched and instantiated at most once, and a failed load tried again at
// the next use.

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
