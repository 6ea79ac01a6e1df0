// The page: builds the live shear cell in granshear's wasm module, steps it a few dozen steps
// per animation frame, draws the discs, the energy per disc and the area-fraction profile
// nu(y), and after CHECK_STEPS steps of the golden scene compares its state hash with the one
// tests/golden.rs pins (pinned.js, written by web/build.sh from that file). The verdict also goes
// into the page title, which the headless-browser check (web/check.sh) reads.
//
// ?check steps the golden scene to CHECK_STEPS at once, in the same frame-sized chunks, before
// the first frame (headless browsers draw few animation frames). ?bench=N first runs the golden
// case N times in one blocking loop and shows the best rate (web/speed.sh reads it).
import { load } from "./kernel.js";
import { PINNED } from "./pinned.js";

const CHECK_STEPS = 2000;
const GOLDEN = "frictional_ab2_walls";
const FRAME_BUDGET_MS = 10;
const HISTORY = 600;

const $ = (id) => document.getElementById(id);
const kernel = await load(await (await fetch("granshear.wasm")).arrayBuffer());
const params = new URLSearchParams(location.search);

const controls = {
  speed: { input: $("speed-in"), out: $("speed-out"), golden: 1, digits: 1 },
  e: { input: $("e-in"), out: $("e-out"), golden: kernel.thesisRestitution(), digits: 3 },
  mu: { input: $("mu-in"), out: $("mu-out"), golden: 0.2, digits: 2 },
};
let golden = true;
let history = [];
let stepsPerFrame = 20;
let computeMs = 0;
let computeSteps = 0;
let checked = false;
let running = false;

function showControls() {
  for (const c of Object.values(controls)) c.out.value = Number(c.input.value).toFixed(c.digits);
}

/** Shows why the cell stopped (or clears the message). */
function fail(message) {
  $("error").hidden = !message;
  $("error").textContent = message ? `stopped: ${message}` : "";
}

function rebuild(toGolden) {
  golden = toGolden;
  try {
    if (golden) {
      for (const c of Object.values(controls)) c.input.value = String(c.golden);
      kernel.buildGolden();
    } else {
      const v = (k) => Number(controls[k].input.value);
      kernel.buildCustom(v("speed"), v("e"), v("mu"));
    }
    fail("");
  } catch (err) {
    fail(err.message);
  }
  showControls();
  history = [];
  checked = false;
  $("scene-name").textContent = golden ? `golden: ${GOLDEN}` : "custom (controls)";
  $("check-steps").textContent = String(CHECK_STEPS);
  $("hash").textContent = "running...";
  $("desktop").textContent = golden ? PINNED[GOLDEN] : "none pinned for this scene";
  $("verdict").textContent = "";
  $("verdict").className = "";
}

/** At CHECK_STEPS: the hash, and for the golden scene the comparison with the desktop's. */
function check() {
  const hash = kernel.hash();
  $("hash").textContent = hash;
  if (!golden) {
    $("verdict").textContent = "custom scene: nothing to compare";
    return;
  }
  const ok = hash === PINNED[GOLDEN];
  $("verdict").textContent = ok ? "MATCH" : "MISMATCH";
  $("verdict").className = ok ? "match" : "mismatch";
  document.title = `granshear ${GOLDEN} steps=${CHECK_STEPS} hash=${hash} desktop=${PINNED[GOLDEN]} ${ok ? "MATCH" : "MISMATCH"}`;
}

function advance() {
  let n = stepsPerFrame;
  if (!checked) n = Math.min(n, CHECK_STEPS - kernel.steps());
  const t0 = performance.now();
  kernel.run(n);
  const dt = performance.now() - t0;
  computeMs += dt;
  computeSteps += n;
  // Move halfway towards the step count that would take FRAME_BUDGET_MS (double if too fast to
  // time).
  const target = dt > 0 ? n * FRAME_BUDGET_MS / dt : 2 * n;
  stepsPerFrame = Math.max(1, Math.min(2000, Math.round((stepsPerFrame + target) / 2)));
  if (!checked && kernel.steps() >= CHECK_STEPS) {
    checked = true;
    check();
  }
  history.push([kernel.time(), kernel.energy()]);
  if (history.length > HISTORY) history.shift();
}

/** Cell coordinates (x in [0, W), y in [-H/2, H/2]) to canvas pixels, y up. */
function mapper(canvas) {
  const w = kernel.width(), h = kernel.height();
  const s = Math.min(canvas.width / w, canvas.height / (h + 2));
  return { s, x: (x) => x * s, y: (y) => canvas.height / 2 - y * s };
}

function drawCell() {
  const canvas = $("cell"), g = canvas.getContext("2d");
  const m = mapper(canvas), n = kernel.discs(), frame = kernel.frame();
  g.clearRect(0, 0, canvas.width, canvas.height);
  g.strokeStyle = "#999";
  for (const yw of [-kernel.height() / 2, kernel.height() / 2]) {
    g.beginPath(); g.moveTo(0, m.y(yw)); g.lineTo(canvas.width, m.y(yw)); g.stroke();
  }
  const r = 0.5 * m.s;
  for (let i = 0; i < n; i++) {
    const vx = Math.max(-1, Math.min(1, frame[3 * i + 2]));
    g.fillStyle = `hsl(${vx > 0 ? 0 : 220}, 75%, ${85 - 40 * Math.abs(vx)}%)`;
    g.beginPath(); g.arc(m.x(frame[3 * i]), m.y(frame[3 * i + 1]), r, 0, 2 * Math.PI); g.fill();
  }
  g.fillStyle = "#777";
  for (let k = 0, o = 3 * n; k < kernel.wallDiscs(); k++, o += 2) {
    for (const shift of [-kernel.width(), 0, kernel.width()]) {
      g.beginPath(); g.arc(m.x(frame[o] + shift), m.y(frame[o + 1]), r, 0, 2 * Math.PI); g.fill();
    }
  }
}

function drawProfile() {
  const canvas = $("profile"), g = canvas.getContext("2d");
  const m = mapper($("cell")), nu = kernel.nu(), h = kernel.height();
  const mean = kernel.discs() * Math.PI / 4 / (kernel.width() * h);
  const top = Math.max(0.3, ...nu), px = (v) => 20 + (canvas.width - 30) * v / top;
  g.clearRect(0, 0, canvas.width, canvas.height);
  g.fillStyle = "#555"; g.font = "12px sans-serif";
  g.fillText("nu(y)", 60, 14);
  g.fillText("0", 16, canvas.height - 4); g.fillText(top.toFixed(2), canvas.width - 30, canvas.height - 4);
  g.strokeStyle = "#bbb"; g.setLineDash([4, 4]);
  g.beginPath(); g.moveTo(px(mean), m.y(-h / 2)); g.lineTo(px(mean), m.y(h / 2)); g.stroke();
  g.setLineDash([]); g.strokeStyle = "#c40"; g.lineWidth = 2; g.beginPath();
  nu.forEach((v, k) => {
    const y = m.y(-h / 2 + (k + 0.5) * h / nu.length);
    if (k === 0) g.moveTo(px(v), y); else g.lineTo(px(v), y);
  });
  g.stroke(); g.lineWidth = 1;
}

function drawEnergy() {
  const canvas = $("energy"), g = canvas.getContext("2d");
  g.clearRect(0, 0, canvas.width, canvas.height);
  g.fillStyle = "#555"; g.font = "12px sans-serif";
  g.fillText("kinetic energy per disc vs time", 40, 14);
  if (history.length < 2) return;
  const t0 = history[0][0], t1 = history[history.length - 1][0];
  const top = Math.max(...history.map((p) => p[1])) * 1.1 || 1;
  const x = (t) => 40 + (canvas.width - 50) * (t - t0) / (t1 - t0 || 1);
  const y = (e) => canvas.height - 20 - (canvas.height - 40) * e / top;
  g.fillText(top.toPrecision(2), 2, y(top) + 4); g.fillText("0", 28, y(0) + 4);
  g.fillText(`t = ${t0.toFixed(1)} .. ${t1.toFixed(1)}`, 40, canvas.height - 4);
  g.strokeStyle = "#06c"; g.beginPath();
  history.forEach(([t, e], k) => (k === 0 ? g.moveTo(x(t), y(e)) : g.lineTo(x(t), y(e))));
  g.stroke();
}

function readout() {
  $("steps").textContent = String(kernel.steps());
  $("time").textContent = kernel.time().toFixed(2);
  $("energy-now").textContent = kernel.energy().toFixed(4);
  // Under a headless browser's virtual time the clock stands still while the page computes.
  const rate = computeMs > 0
    ? `${(kernel.discs() * computeSteps / (computeMs / 1000)).toExponential(2)} particle-steps/s`
    : "(clock not advancing)";
  $("speed").textContent = `${rate}, ${stepsPerFrame} steps/frame`;
}

function frame() {
  try {
    advance();
  } catch (err) {
    fail(err.message);
    running = false;
    return;
  }
  drawCell(); drawProfile(); drawEnergy(); readout();
  requestAnimationFrame(frame);
}

/** Starts the animation loop unless it runs. */
function start() {
  if (running) return;
  running = true;
  requestAnimationFrame(frame);
}

function bench(repeats) {
  const c = kernel.goldenCases().find((k) => k.name === GOLDEN);
  let best = Infinity, hash = "";
  for (let r = 0; r < repeats; r++) {
    const t0 = performance.now();
    hash = kernel.goldenHash(c.index);
    best = Math.min(best, performance.now() - t0);
  }
  const row = document.createElement("tr");
  row.innerHTML = `<th>golden run (best of ${repeats})</th><td id="bench">${(best).toFixed(1)} ms, ` +
    `${(c.particleSteps / (best / 1000)).toExponential(3)} particle-steps/s, ${hash}</td>`;
  $("speed").closest("table").append(row);
}

for (const c of Object.values(controls)) {
  c.input.addEventListener("change", () => { rebuild(false); start(); });
  c.input.addEventListener("input", showControls);
}
$("golden").addEventListener("click", () => { rebuild(true); start(); });
if (params.has("bench")) bench(Number(params.get("bench")) || 3);
rebuild(true);
if (params.has("check")) {
  while (!checked) advance();
}
start();
