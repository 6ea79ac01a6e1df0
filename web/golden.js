// Runs the golden scenes of tests/golden.rs in granshear's wasm module under Node and prints
// each state hash as tests/golden.rs does ("name: 0x..."), with the time it took and the
// particle-steps per second; web/check.sh compares the hashes with the pinned ones. Then the
// embedded scenes (embedded/src/scene.rs, f64 and f32), which the module checks against the
// hashes pinned there: "embedded: N checks, M mismatches".
//
// Usage: node web/golden.js [path/to/granshear.wasm] [repeats]
import { readFile } from "node:fs/promises";
import { load } from "./www/kernel.js";

const wasm = process.argv[2] ?? new URL("./www/granshear.wasm", import.meta.url);
const repeats = Number(process.argv[3] ?? 1);
const kernel = await load(await readFile(wasm));
for (const c of kernel.goldenCases()) {
  let best = Infinity;
  let hash;
  for (let r = 0; r < repeats; r++) {
    const t0 = performance.now();
    hash = kernel.goldenHash(c.index);
    best = Math.min(best, (performance.now() - t0) / 1000);
  }
  const rate = (c.particleSteps / best).toExponential(3);
  const ms = (best * 1000).toFixed(1);
  console.log(`${c.name}: ${hash} (${ms} ms, ${rate} particle-steps/s, best of ${repeats})`);
}
const embedded = kernel.embeddedCheck();
console.log(`embedded: ${embedded.checks} checks, ${embedded.mismatches} mismatches`);
