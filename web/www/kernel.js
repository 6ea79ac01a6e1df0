// Loads granshear's wasm module (web/src) and wraps its exports: plain numbers and pointers into
// the module's memory, no generated glue. Shared by the page (app.js) and the Node check
// (web/golden.js).

/** A u64 state hash (a BigInt from wasm) as the 0x%016x text tests/golden.rs prints. */
export function hex(hash) {
  return "0x" + BigInt.asUintN(64, hash).toString(16).padStart(16, "0");
}

/** Instantiates the module from its bytes and returns the kernel's interface. */
export async function load(bytes) {
  const { instance } = await WebAssembly.instantiate(bytes, {});
  const x = instance.exports;
  const f64s = (ptr, n) => new Float64Array(x.memory.buffer, ptr, n);
  const status = (code) => {
    const what = ["ok", "the restitution must be in (0, 1]", "the kernel rejected the scene",
      "the random initial state could not be placed", "a step failed", "no cell is built"];
    if (code !== 0) throw new Error(what[code] ?? `status ${code}`);
  };
  return {
    /** The golden cases: [{index, name, particleSteps}], in tests/golden.rs's names. */
    goldenCases() {
      const out = [];
      for (let i = 0; i < x.golden_cases(); i++) {
        const name = new TextDecoder().decode(
          new Uint8Array(x.memory.buffer, x.golden_name(i), x.golden_name_len(i)));
        out.push({ index: i, name, particleSteps: x.golden_particle_steps(i) });
      }
      return out;
    },
    /** The embedded scenes' checks against their pinned hashes: {checks, mismatches}. */
    embeddedCheck: () => ({ checks: x.embedded_checks(), mismatches: x.embedded_mismatches() }),
    /** Runs golden case `index` and returns its state hash as hex text. */
    goldenHash: (index) => hex(x.golden_hash(index)),
    thesisRestitution: () => x.thesis_restitution(),
    /** The live cell: the golden scene, or one with the given wall speed, e and mu. */
    buildGolden: () => status(x.live_golden()),
    buildCustom: (speed, e, mu) => status(x.live_custom(speed, e, mu)),
    run: (steps) => status(x.live_run(steps)),
    steps: () => x.live_steps(),
    time: () => x.live_time(),
    hash: () => hex(x.live_hash()),
    energy: () => x.live_energy(),
    width: () => x.live_width(),
    height: () => x.live_height(),
    discs: () => x.live_discs(),
    wallDiscs: () => x.live_wall_discs(),
    /** x, y, vx per free disc, then x, y per wall disc (a view: read before the next call). */
    frame: () => f64s(x.live_frame(), 3 * x.live_discs() + 2 * x.live_wall_discs()),
    /** nu per slab from the lower wall up (a view: read before the next call). */
    nu: () => f64s(x.live_nu(), x.live_bins()),
  };
}
