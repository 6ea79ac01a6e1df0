// Drives headless Chromium over the DevTools protocol (--remote-debugging-pipe: commands on fd 3,
// replies on fd 4, each JSON message ended by a NUL byte): opens URL, waits until the element
// with id ELEMENT has text, prints it and closes the browser. web/speed.sh uses it for the
// page's ?bench timing, which needs the real clock (the --virtual-time-budget that --dump-dom
// needs stops performance.now() while the page computes).
//
// Usage: node web/cdp.js CHROMIUM URL ELEMENT USER_DATA_DIR [TIMEOUT_SECONDS, default 120]
import { spawn } from "node:child_process";

const [browser, url, element, profile, limit = "120"] = process.argv.slice(2);
const flags = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
  "--disable-background-networking", "--disable-component-update", "--disable-sync",
  `--user-data-dir=${profile}`, "--remote-debugging-pipe", "about:blank"];
const child = spawn(browser, flags, { stdio: ["ignore", "ignore", "ignore", "pipe", "pipe"] });
const [toBrowser, fromBrowser] = [child.stdio[3], child.stdio[4]];
const pending = new Map();
let nextId = 0;
let buffered = "";
fromBrowser.setEncoding("utf8");
fromBrowser.on("data", (chunk) => {
  buffered += chunk;
  for (let end; (end = buffered.indexOf("\0")) >= 0; buffered = buffered.slice(end + 1)) {
    const msg = JSON.parse(buffered.slice(0, end));
    pending.get(msg.id)?.(msg);
    pending.delete(msg.id);
  }
});
const send = (method, params = {}, sessionId = undefined) => new Promise((resolve) => {
  const id = ++nextId;
  pending.set(id, resolve);
  toBrowser.write(JSON.stringify({ id, method, params, sessionId }) + "\0");
});

const timer = setTimeout(() => {
  console.error(`web/cdp.js: no text in #${element} after ${limit} s`);
  child.kill();
  process.exit(1);
}, Number(limit) * 1000);
const { result: { targetId } } = await send("Target.createTarget", { url });
const { result: { sessionId } } = await send("Target.attachToTarget", { targetId, flatten: true });
const expression = `document.getElementById(${JSON.stringify(element)})?.textContent ?? ""`;
for (;;) {
  const reply = await send("Runtime.evaluate", { expression, returnByValue: true }, sessionId);
  const text = reply.result?.result?.value ?? "";
  if (text) {
    console.log(text);
    break;
  }
  await new Promise((r) => setTimeout(r, 100));
}
clearTimeout(timer);
await send("Browser.close");
