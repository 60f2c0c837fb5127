// Types for the JavaScript type check (jsconfig.site.json): site/app/exercise.js imports
// '../pkg/hypercam_exercise.js' with the first exercise, which `npm run build` writes into
// dist/pkg/ with wasm-bindgen (--target web, --no-typescript) from web/exercise/ (the exercise
// module). This is what wasm-bindgen would declare for web/exercise/src/bindings.rs, less the
// wasm's internal exports: keep it in step with that file.

/** The exercise of the state (JSON: kind, title, question, form, fields, hints, answers_hidden, answer); throws naming the key. */
export function pose(state: string): string;
/** Marks an answer to the state's exercise (JSON: verdict, said, state); throws naming the key or the field. */
export function check(state: string, answer: string): string;
/** The state of the next exercise of the same kind. */
export function next(state: string): string;

export type { InitInput, InitOutput } from './init.js';

/** Loads and instantiates hypercam_exercise_bg.wasm (beside the glue, by default). */
declare const init: import('./init.js').Init;
export default init;
