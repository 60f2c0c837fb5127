// @ts-check
// When the state reaches the URL (site/app/schedule.js, decision 69), on a clock the test
// drives: what the schedule decides, to the millisecond, however fast the machine is.
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { MAX_WAIT_MS, REST_MS, WriteSchedule } from '../../site/app/schedule.js';

/** A clock whose time moves only when told: its timers run in due order as time passes. */
function fakeClock() {
  let now = 0;
  let nextId = 1;
  /** @type {Map<number, { at: number, fn: () => void }>} */
  const timers = new Map();
  return {
    now: () => now,
    setTimer: (fn, ms) => {
      const id = nextId++;
      timers.set(id, { at: now + Math.max(0, ms), fn });
      return id;
    },
    clearTimer: (id) => timers.delete(id),
    /** Moves time to `t`, running each timer due on the way at its own time. */
    advanceTo(t) {
      for (;;) {
        const due = [...timers].filter(([, x]) => x.at <= t).sort((a, b) => a[1].at - b[1].at || a[0] - b[0])[0];
        if (!due) break;
        timers.delete(due[0]);
        now = due[1].at;
        due[1].fn();
      }
      now = t;
    },
    pending: () => timers.size,
  };
}

/**
 * A schedule on a fake clock whose writes are recorded: `changes` are the times of the state's
 * changes; `outcomes(n)` is what the n-th write returns (default 'written').
 */
function run(changes, { until = Math.max(0, ...changes) + 5000, outcomes = () => 'written' } = {}) {
  const clock = fakeClock();
  const writes = [];
  const schedule = new WriteSchedule(() => {
    writes.push(clock.now());
    return outcomes(writes.length);
  }, clock);
  for (const t of changes) {
    clock.advanceTo(t);
    schedule.changed();
  }
  clock.advanceTo(until);
  return { writes, clock, schedule };
}

/** Times from `from` to `to` every `step` ms. */
const every = (step, from, to) => Array.from({ length: Math.floor((to - from) / step) + 1 }, (_, i) => from + i * step);

describe('the hash write schedule', () => {
  test('a click long after the last write is written at once: by a timer of 0 ms', () => {
    const clock = fakeClock();
    const writes = [];
    const schedule = new WriteSchedule(() => (writes.push(clock.now()), 'written'), clock);
    clock.advanceTo(5000);
    schedule.changed();
    // Not within the call: a hashchange already queued (the user's) is handled first.
    assert.deepEqual(writes, []);
    clock.advanceTo(5000);
    assert.deepEqual(writes, [5000]);
    assert.equal(clock.pending(), 0);
  });

  test('a second click within 250 ms waits until the state has rested 250 ms', () => {
    assert.deepEqual(run([1000, 1100]).writes, [1000, 1100 + REST_MS]);
    // A third change before that moves it on; a change 250 ms after the last write is at once.
    assert.deepEqual(run([1000, 1100, 1300]).writes, [1000, 1300 + REST_MS]);
    assert.deepEqual(run([1000, 1000 + REST_MS]).writes, [1000, 1000 + REST_MS]);
  });

  test('a drag (a change every 16 ms for 3 s) is written once a second, its end state when it rests', () => {
    const { writes } = run(every(16, 1000, 4000));
    // The first change at once; then the oldest unwritten change waits at most a second: the
    // drag's changes never rest 250 ms, so each write is MAX_WAIT_MS after the first change
    // after the write before (1016 after 1000, 2024 after 2016, ...); the last change, at 3992,
    // is in the write at 4032.
    assert.deepEqual(writes, [1000, 2016, 3024, 4032]);
    for (let i = 1; i < writes.length; i++) assert.ok(writes[i] - writes[i - 1] <= MAX_WAIT_MS + 16);
  });

  test('30 s of dragging: about 30 writes (Safari refuses more than 100 in 30 s)', () => {
    const { writes } = run(every(16, 0, 30_000));
    // At 0, then every 1008 ms (a second after the first change after a write): 30 in 30 s, and
    // the end state.
    assert.equal(writes.length, 31);
    assert.equal(writes.filter((t) => t < 30_000).length, 30);
    for (let i = 1; i < writes.length; i++) assert.ok(writes[i] - writes[i - 1] >= REST_MS, 'never two writes within 250 ms');
  });

  test('a drag that stops: the end state 250 ms after the last change (or the second, if sooner)', () => {
    // Changes until 1500: written at 0, then the changes from 16 on are due at 1016 (a second),
    // the next from 1032 on would be at 2032, but the state rests from 1500: at 1750.
    assert.deepEqual(run(every(16, 0, 1500)).writes, [0, 1016, 1500 - (1500 % 16) + REST_MS]);
  });

  test('a write due now goes ahead: a change right after it does not hold it back', () => {
    // Two changes at the same time: the first is written at once, the second waits its 250 ms.
    assert.deepEqual(run([1000, 1000]).writes, [1000, 1250]);
  });

  test('a refused write (over the browser\'s limit) is made again a second later', () => {
    const { writes } = run([1000], { outcomes: (n) => (n === 1 ? 'refused' : 'written') });
    assert.deepEqual(writes, [1000, 1000 + MAX_WAIT_MS]);
  });

  test('a skipped write (a navigation on its way) keeps the last write\'s time; cancel() drops what waits', () => {
    // The write at 1000 is skipped: the next change, at 1100, is then written at once.
    assert.deepEqual(run([1000, 1100], { outcomes: (n) => (n === 1 ? 'skipped' : 'written') }).writes, [1000, 1100]);
    const clock = fakeClock();
    const writes = [];
    const schedule = new WriteSchedule(() => (writes.push(clock.now()), 'written'), clock);
    schedule.changed();
    clock.advanceTo(100);
    schedule.changed();
    assert.ok(schedule.pending);
    schedule.cancel();
    clock.advanceTo(5000);
    assert.deepEqual(writes, [0]);
    assert.equal(schedule.pending, false);
  });
});
