// The browser surface under load, in headless Chromium against `versor run --headless --audio none`: a
// patch of 500-odd nodes becomes interactive (the first screenful of controls drawn with the tree's
// values, the WebSocket open; the rest made a screenful a frame), and while python3-liblo sets 100 nodes 60 times a second the page keeps drawing frames and
// answering, and ends showing the last values sent. The figures (ms from the navigation's start; frame
// intervals; the page's answers) are printed, not asserted: the machine is shared (docs/browser.md quotes
// them).
//
//     node load.test.mjs VERSOR
import { spawn } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { check, chromium, curl, freePort, importPuppeteer, median, scratch, Server, treeNodes, waitFor } from "./support.mjs";

const [versor] = process.argv.slice(2);
const dir = scratch("web-load");
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const say = (what) => console.log("web.load: " + what);

// 20 frames: each has its pose, generators and parameters (25 nodes), beside the server's own
const entities = 20;
let text = 'name = "load"\n\n[output]\nspatialiser = "stereo"\nblock_size = 256\n';
for (let k = 0; k < entities; ++k) text += `\n[[entity]]\nname = "e${k}"\nposition = [${(k % 6) - 2.5}, 0, ${Math.floor(k / 6) - 1}]\n`;
const patch = path.join(dir, "load.toml");
fs.writeFileSync(patch, text);

const puppeteer = await importPuppeteer();
const server = new Server(versor, patch, { oscPort: await freePort() });
let browser = null;
try {
  await server.start();
  const nodes = treeNodes(JSON.parse(await curl(server.url + "/")));
  check(nodes.size >= 500, "the load patch has only " + nodes.size + " nodes");
  browser = await chromium(puppeteer, dir);
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 900 });

  // interactive: loads measured from the navigation's start (the page's own clock), median of 3
  const interactive = [],
    valued = [],
    loaded = [],
    built = [];
  for (let i = 0; i < 3; ++i) {
    await page.goto(server.url + "/web/", { waitUntil: "load" });
    await waitFor("every value pushed", () => page.evaluate(() => window.versorPage.valued !== null && window.versorPage.interactive !== null), 5000);
    const s = await page.evaluate(() => [window.versorPage.interactive, window.versorPage.valued, window.versorPage.controls,
      performance.getEntriesByType("navigation")[0].loadEventStart, window.versorPage.built]);
    check(s[2] === nodes.size, `${s[2]} controls for ${nodes.size} nodes`);
    interactive.push(s[0]);
    valued.push(s[1]);
    loaded.push(s[3]);
    built.push(s[4]);
  }
  say(`${nodes.size} nodes, ms from the navigation's start: the page's files loaded ${loaded.map((x) => x.toFixed(0)).join(", ")}; ` +
    `interactive (the first screenful of controls drawn with the tree's values, the WebSocket open) ${interactive.map((x) => x.toFixed(0)).join(", ")}; ` +
    `every control made ${built.map((x) => x.toFixed(0)).join(", ")}; ` +
    `every LISTEN answered ${valued.map((x) => x.toFixed(0)).join(", ")}`);
  // the figures are the report (the machine is shared: speed is not asserted), only a page that never
  // becomes usable fails
  check(median(interactive) <= 10000, "the page is not interactive within 10 s: median " + median(interactive) + " ms");

  // 100 nodes set 60 times a second for 2 s, from python3-liblo (one bundle a frame)
  const addresses = [];
  for (let k = 0; addresses.length < 100; ++k)
    for (const p of ["color/r", "color/g", "color/b", "alpha", "line_width"]) addresses.push(`/scene/e${k}/${p}`);
  const ticks = 120;
  const last = (i) => (i === 4 ? ((ticks - 1) % 60) / 10 : ((ticks - 1) % 100) / 100); // line_width 0 … 5.9, the rest 0 … 0.99
  const script = `
import liblo, sys, time
port, ticks = int(sys.argv[1]), int(sys.argv[2])
addresses = sys.argv[3:]
t = liblo.Address("127.0.0.1", port)
start = time.monotonic()
for k in range(ticks):
    b = liblo.Bundle()
    for i, a in enumerate(addresses):
        b.add(liblo.Message(a, ("f", (k % 60) / 10 if a.endswith("line_width") else (k % 100) / 100)))
    liblo.send(t, b)
    time.sleep(max(0, start + (k + 1) / 60 - time.monotonic()))
`;
  // the display frames of the page at rest, to compare
  const idle = await page.evaluate(() => new Promise((done) => {
    const t = [];
    const f = (x) => (t.push(x), t.length < 61 ? requestAnimationFrame(f) : done(t.slice(1).map((v, i) => v - t[i])));
    requestAnimationFrame(f);
  }));
  await page.evaluate(() => {
    window.frameTimes = [];
    const f = (t) => {
      window.frameTimes.push(t);
      if (window.frameTimes.length < 100000) requestAnimationFrame(f);
    };
    requestAnimationFrame(f);
  });
  const received0 = await page.evaluate(() => window.versorPage.received);
  const sender = spawn("/usr/bin/python3", ["-c", script, String(server.oscPort), String(ticks), ...addresses], { stdio: "inherit" });
  const done = new Promise((r) => sender.once("exit", r));
  const answers = [];
  let finished = false;
  done.then(() => (finished = true));
  while (!finished) {
    const t0 = performance.now();
    await page.evaluate(() => document.querySelectorAll(".control").length);
    answers.push(performance.now() - t0);
    await sleep(50);
  }
  check((await done) === 0, "the sender failed");
  const expectShown = addresses.map((a, i) => [a, last(i % 5)]);
  await waitFor("the last values sent, shown", () => page.evaluate((want) => want.every(([a, v]) => {
    const c = document.querySelector(`[data-address="${a}"] .value`);
    return c && Math.abs(Number(c.textContent.split(" ")[0]) - v) < 1e-3;
  }), expectShown), 3000);
  const [frames, received] = await page.evaluate(() => [window.frameTimes, window.versorPage.received]);
  const gaps = frames.slice(1).map((t, i) => t - frames[i]);
  gaps.sort((x, y) => x - y);
  const p95 = gaps[Math.floor(gaps.length * 0.95)];
  say(`100 nodes at 60/s for ${ticks / 60} s: ${received - received0} packets received by the page; frames every ${median(gaps).toFixed(1)} ms (median; ${median(idle).toFixed(1)} ms at rest), 95% within ${p95.toFixed(1)} ms, longest ${gaps[gaps.length - 1].toFixed(1)} ms; the page answered in ${median(answers).toFixed(1)} ms (median), ${Math.max(...answers).toFixed(1)} ms at most`);
  check(frames.length >= 10, "the page drew " + frames.length + " frames in " + ticks / 60 + " s of updates");
  check((await server.stop()) === 0, "versor run did not exit 0: " + server.stderr);
  console.log("web.load: passed");
} finally {
  if (browser) await browser.close();
  await server.stop();
  fs.rmSync(dir, { recursive: true, force: true });
}
