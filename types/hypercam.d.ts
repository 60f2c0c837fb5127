// Types for the JavaScript type check (`npm run lint:js`, see jsconfig.json): the page's
// `window.hypercam` API (site/app/api.js makes it; the browser tests and scripts read it in
// page.evaluate). The reports are the CLI's JSON, left untyped here.

interface HypercamApi {
  /** Resolves after the first frame has been drawn. */
  ready: Promise<void>;
  /** ms from navigation start to the first frame (null before). */
  readonly firstFrameMs: number | null;
  frames(): number;
  /** The report (same JSON as `hypercam inspect`) of the state last drawn. */
  state(): any;
  canonical(): string;
  /** Views, arcball and q's point, in CSS px of the page (null until known). */
  layout(): any;
  /** The numbers panel's rows of the last frame, [[label, text], ...]. */
  numbers(): [string, string][] | null;
  paused(): null | 'lost' | 'offscreen';
  wasmBytes(): number;
  testPanic(): void;
  /** The PNG of the state last drawn (1920 x 1080 by default): `hypercam render`'s bytes. */
  png(options?: { width?: number; height?: number; scale?: number }): Promise<Uint8Array>;
  notice(): string;
  /** Resolves with the report after the next frame has drawn state string s. */
  set(s: string): Promise<any>;
  /**
   * Marks an answer (`q=w,x,y,z`, `euler=A,B,C`, `m=` nine numbers, `ndc=x,y,z`) to the state's
   * exercise; resolves with the verdict (`hypercam check`'s JSON) once a frame has shown it.
   */
  answer(text: string): Promise<{ correct: boolean; error: number; tolerance: number; diagnosis: string | null; message: string }>;
}

interface Window {
  hypercam: HypercamApi;
}
