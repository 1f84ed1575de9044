// The browser surface in headless Chromium (Debian's, driven by puppeteer-core) against `versor run
// --headless --audio none`: the page is served by the OSCQuery server and lays itself out from its tree
// (one control for each node, the kind by type and range, grouped), shows the patch's layout with its
// names as text, moves the server's values (read back by curl: a slider, a pose's ball, a phone's pad
// touched) and follows values set by oscsend; a value
// out of range or of the wrong type gets the /fail a UDP client gets; a slider's change is heard within
// 20 ms (the recording's onset against the server's own wall-clock-to-sample map); a reload adds and
// removes controls without a page reload; the page reconnects and rebuilds across a server restart.
//
//     node page.test.mjs VERSOR PATCH_DIR OTHER_PATCH
import { spawnSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { check, chromium, fail, curl, freePort, importPuppeteer, median, oscsend, pythonReply, readWav, scratch, Server,
  statusReply, treeNodes, waitFor } from "./support.mjs";

const [versor, patches, otherPatch] = process.argv.slice(2);
const dir = scratch("web-page");
const patch = path.join(dir, "stage.toml");
fs.copyFileSync(path.join(patches, "stage.toml"), patch);
const take = path.join(dir, "take.wav");
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
// an element scrolled into view and its box once the page has settled (groups off screen are laid out
// only when they come near it: content-visibility)
async function boxOf(el) {
  for (let last = null; ; ) {
    await el.scrollIntoView();
    await el.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const b = await el.boundingBox();
    if (last && b.x === last.x && b.y === last.y) return b;
    last = b;
  }
}
const step = (what) => console.log("web.page: " + what);

// a --web-root that is not a folder: one message and exit 1, before anything is served
const bad = spawnSync(versor, ["run", patch, "--headless", "--audio", "none", "--quiet", "--osc-port", "0", "--oscquery-port", "0",
  "--no-mdns", "--web-root", path.join(dir, "nothing")], { encoding: "utf8", timeout: 15000 });
check(bad.status === 1 && bad.stderr.includes(`--web-root: '${path.join(dir, "nothing")}' is not a folder`),
  "a bad --web-root: exit " + bad.status + ", " + bad.stderr);

const puppeteer = await importPuppeteer();
const oscPort = await freePort();
const a = new Server(versor, patch, { oscPort, extra: ["--record", take] });
let b = null;
let browser = null;
try {
  await a.start();
  browser = await chromium(puppeteer, dir);
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 900 });
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  // (while the server is away, the page's tries to reach it fail: expected, and not the page's error)
  page.on("console", (m) => m.type() === "error" && !/ERR_CONNECTION_REFUSED/.test(m.text()) && errors.push(m.text() + " " + JSON.stringify(m.location())));

  // a browser asking for / is sent to /web/
  const response = await page.goto(a.url + "/", { waitUntil: "load" });
  check(page.url() === a.url + "/web/", "GET / from a browser did not lead to /web/: " + page.url());
  check(response.headers()["content-security-policy"]?.includes("default-src 'self'"), "no CSP on the page");
  await waitFor("the first build", () => page.evaluate(() => window.versorPage.valued !== null));
  step("loaded, built in " + (await page.evaluate(() => window.versorPage.built.toFixed(0))) + " ms");

  // the patch's layout: its controls in its order, labels and groups as text; a name is never HTML
  const laid = await page.evaluate(() =>
    [...document.querySelectorAll("#controls .control")].map((c) => [c.dataset.address, c.querySelector(".name").textContent,
      c.closest(".group").querySelector("summary").textContent]));
  check(JSON.stringify(laid) === JSON.stringify([["/voice/tone/frequency", "<b>pitch</b>", "sound"], ["/scene/ball/position", "where", "stage"]]),
    "the patch's layout is not shown as written: " + JSON.stringify(laid));
  const missing = await page.$eval("#missing", (e) => [e.hidden, e.textContent]);
  check(!missing[0] && missing[1].includes("/voice/nothing/here"), "the layout's unknown address is not said: " + missing);
  const html = await page.evaluate(() => ({
    title: document.getElementById("title").textContent,
    tags: document.querySelectorAll("img, b, #controls script").length,
    pwned: window.pwned,
  }));
  check(html.title === '<img src=x onerror="window.pwned=1"> stage & <b>test</b>' && html.tags === 0 && html.pwned === undefined,
    "a name became HTML: " + JSON.stringify(html));
  step("the patch's layout shown, its names as text");

  // the meters: /status's fields, and the output's levels where the server streams them to the page
  // (/notify 1 over the WebSocket): a bar per channel of the stereo output, or the server's refusal
  const meters = await waitFor("the meters", () => page.evaluate(() => {
    const load = document.querySelector('[data-meter="load"]').textContent;
    const bars = document.querySelectorAll(".levels .bar").length;
    const refused = window.versorPage.fails.some((f) => f[0] === "/notify");
    return load.endsWith(" %") && (bars > 0 || refused) ? { load, bars, refused } : null;
  }));
  check(meters.refused || meters.bars === 2, "level bars for " + meters.bars + " channels, not the output's 2");
  step(`meters: DSP load ${meters.load}; ${meters.refused ? "no levels (the server streams none to a WebSocket)" : "a level bar for each of the 2 channels"}`);

  // the generated layout: one control for each node of the tree curl reads
  await page.click("#layout");
  const nodes = treeNodes(JSON.parse(await curl(a.url + "/")));
  await waitFor("every node's control", () => page.evaluate((n) => document.querySelectorAll("#controls .control").length === n, nodes.size));
  const shown = await page.evaluate(() => Object.fromEntries([...document.querySelectorAll("#controls .control")].map((c) => [c.dataset.address, c.dataset.kind])));
  for (const address of nodes.keys()) check(address in shown, "no control for " + address);
  check(Object.keys(shown).length === nodes.size, "controls that are not nodes: " + Object.keys(shown).filter((x) => !nodes.has(x)));
  const kinds = {
    "/voice/tone/frequency": "slider", // 1 … 20000 Hz: exponential
    "/voice/tone/gain_db": "slider",
    "/scene/ball/visible": "toggle",
    "/scene/listener/orientation": "rotor",
    "/scene/ball/pose": "pose",
    "/scene/ball/position": "position",
    "/mapping/0/in": "xy",
    "/mapping/0/curve": "choice",
    "/mapping/0/from": "readout",
    "/patch/reload": "button",
    "/patch/load": "form",
    "/scene/ball/twist": "fields",
  };
  for (const [address, kind] of Object.entries(kinds)) check(shown[address] === kind, `${address}: a ${shown[address]}, not a ${kind}`);
  check(await page.$eval('[data-address="/voice/tone/frequency"]', (e) => e.classList.contains("exponential")), "the frequency's slider is not exponential");
  const groups = await page.evaluate(() => [...document.querySelectorAll("#controls .group")].map((g) => g.dataset.group));
  for (const g of ["scene/ball", "scene/listener", "voice/tone", "voice/ping", "mapping/0", "server"]) check(groups.includes(g), "no group " + g + ": " + groups);
  step(`${nodes.size} nodes, ${nodes.size} controls, grouped (${groups.length} groups)`);

  // a slider moved: the server's value is the slider's (exponential: 1 Hz · 20000^(s/1000)), read by curl
  const slider = await page.$('[data-address="/voice/tone/frequency"] input[type=range]');
  const box = await boxOf(slider);
  await page.mouse.move(box.x + box.width * 0.5, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.7, box.y + box.height / 2, { steps: 5 });
  await page.mouse.up();
  await sleep(500); // the echoes of the drag past: the slider where the server is
  const position = Number(await slider.evaluate((s) => s.value));
  const expected = Math.pow(20000, position / 1000);
  check(position > 600 && position < 800, "the slider did not move: " + position);
  let seen = null;
  const value = await waitFor("the server's frequency", async () => {
    seen = JSON.parse(await curl(a.url + "/voice/tone/frequency?VALUE")).VALUE[0];
    return Math.abs(seen - expected) <= 1e-6 * expected ? seen : null;
  }).catch((e) => fail(e.message + `: ${seen}, not ${expected} (the slider at ${position})`));
  step(`slider at ${position}/1000: the server's frequency ${value} Hz (expected ${expected.toFixed(4)})`);

  // a value set by oscsend appears in the page
  await oscsend(oscPort, "/voice/tone/frequency", "f", 330);
  await waitFor("330 Hz in the page", () => page.$eval('[data-address="/voice/tone/frequency"]', (c) =>
    c.querySelector(".value").textContent === "330 Hz" && c.querySelector("input").value === String(Math.round(Math.log(330) / Math.log(20000) * 1000))));
  step("oscsend's 330 Hz shown, the slider where 330 Hz is");

  // the pose's ball dragged: the server's orientation turns, its position stays (the page's motor
  // M = T R read back through the server's own position and orientation nodes)
  const ball = await page.$('[data-address="/scene/ball/pose"] canvas');
  const bb = await boxOf(ball);
  await page.mouse.move(bb.x + bb.width / 2, bb.y + bb.height / 2);
  await page.mouse.down();
  await page.mouse.move(bb.x + bb.width / 2 + 30, bb.y + bb.height / 2 + 20, { steps: 6 });
  await page.mouse.up();
  const valueOf = (address) => curl(a.url + address + "?VALUE").then((t) => JSON.parse(t).VALUE);
  const turned = await waitFor("the ball's orientation turned", async () => {
    const r = await valueOf("/scene/ball/orientation");
    return Math.abs(r[0]) < 0.9999 ? r : null;
  });
  const kept = await valueOf("/scene/ball/position");
  check(Math.hypot(kept[0], kept[1], kept[2] + 2) < 1e-4, "the pose's drag moved the ball: " + kept);
  check(Math.abs(Math.hypot(...turned) - 1) < 1e-4, "the rotor sent is not a unit: " + turned);
  step(`the pose's ball dragged: orientation ${turned.map((x) => x.toFixed(3)).join(" ")}, position kept at ${kept.join(" ")}`);

  // a phone (touch, a narrow screen) beside the desktop: the patch's layout, its position pad moved by a finger
  const phone = await browser.newPage();
  await phone.setViewport({ width: 390, height: 844, isMobile: true, hasTouch: true });
  await phone.goto(a.url + "/web/", { waitUntil: "load" });
  await waitFor("the phone's page", () => phone.evaluate(() => window.versorPage.valued !== null));
  const pad = await phone.$('[data-address="/scene/ball/position"] .pad');
  const pb = await boxOf(pad);
  const [u, w] = [0.75, 0.25]; // 5 m right, 5 m ahead (z = −5) on the pad's ±10 m
  await phone.touchscreen.touchStart(pb.x + pb.width / 2, pb.y + pb.height / 2);
  await phone.touchscreen.touchMove(pb.x + pb.width * u, pb.y + pb.height * w);
  await phone.touchscreen.touchEnd();
  let at = null;
  const moved = await waitFor("the finger's position at the server", async () => {
    const p = (at = await valueOf("/scene/ball/position"));
    // a touch lands on a whole pixel: within one of the pad's 170 px (0.12 m)
    return Math.abs(p[0] - 5) < 0.15 && Math.abs(p[2] + 5) < 0.15 && Math.abs(p[1]) < 1e-4 ? p : null;
  }).catch(async (e) => fail(e.message + ": " + at + "; the phone sent " + JSON.stringify(await phone.evaluate(() => window.versorPage.inputs))));
  const wide = await phone.evaluate(() => document.documentElement.scrollWidth);
  check(wide <= 390, "the phone's page is wider than its screen: " + wide + " px");
  await phone.close();
  step(`a finger on the phone's pad: the ball at ${moved.map((x) => x.toFixed(3)).join(" ")}; the page ${wide} px wide`);

  // wrong input from the page: the /fail a UDP client (python3-liblo) gets for the same message
  for (const [tag, v] of [["f", 1e6], ["s", "loud"]]) {
    const before = await page.evaluate(() => window.versorPage.fails.length);
    await page.evaluate((tag, v) => window.versor.send("/voice/tone/frequency", [[tag, v]]), tag, v);
    const fail = await waitFor("a /fail in the page", () => page.evaluate((n) => window.versorPage.fails[n], before));
    const udp = await pythonReply(oscPort, "/voice/tone/frequency", tag, v);
    check(JSON.stringify(udp) === JSON.stringify(["/fail", ...fail]),
      "the page's /fail " + JSON.stringify(fail) + " is not the UDP client's " + JSON.stringify(udp));
    check(await page.$eval("#toast", (t, f) => !t.hidden && t.textContent === f.join(" "), fail), "the /fail is not shown");
    step("/fail as a UDP client's: " + fail.join(" "));
  }

  // a slider's change heard: the onset of the ping in the recording against a timetagged calibration
  // (a bundle at wall time Tc is applied at the sample the server renders at Tc)
  const ping = await page.$('[data-address="/voice/ping/gain_db"] input[type=range]');
  const pbox = await boxOf(ping);
  const missesBefore = (await statusReply(oscPort))[4];
  const Tc = Date.now() + 300;
  await page.evaluate((Tc) => {
    window.versor.sendAt(Tc, "/voice/ping/gain_db", [["f", 0]]);
    window.versor.sendAt(Tc + 100, "/voice/ping/gain_db", [["f", -120]]);
  }, Tc);
  await sleep(600);
  const moves = 8;
  const since = await page.evaluate(() => window.versorPage.inputs.length);
  for (let k = 0; k < moves; ++k) {
    await page.mouse.move(pbox.x + 1, pbox.y + pbox.height / 2);
    await page.mouse.down();
    await sleep(40);
    await page.mouse.move(pbox.x + pbox.width * 0.85, pbox.y + pbox.height / 2);
    await sleep(120);
    await page.mouse.move(pbox.x + 1, pbox.y + pbox.height / 2);
    await page.mouse.up();
    await sleep(120 + 13 * k); // not in step with the blocks
  }
  const inputs = (await page.evaluate((n) => window.versorPage.inputs.slice(n), since)).filter(([address, , v]) => address === "/voice/ping/gain_db");
  const rises = inputs.filter(([, , v], i) => v[0] > -60 && (i === 0 || inputs[i - 1][2][0] <= -60)).map(([, t]) => t);
  check(rises.length === moves, "the page sent " + rises.length + " rises, not " + moves);
  // a block past its deadline meanwhile: the audio clock fell behind the wall clock, and an untimed change
  // is then heard at a sample earlier than the wall-clock map says (docs/osc.md, Soak)
  const lateBlocks = (await statusReply(oscPort))[4] - missesBefore;

  // the reload: an entity and its voice added, one removed, in the patch file; /patch/reload by oscsend
  await page.evaluate(() => (window.marker = 1));
  const builds = await page.evaluate(() => window.versorPage.builds);
  fs.writeFileSync(patch, fs.readFileSync(patch, "utf8").replace(/\[\[entity\]\]\nname = "drone"\n[^]*?\n\n/, "").replace("[[mapping]]\nfrom = \"drone.angular_speed\"\nto = \"drone.color.r\"\nin = [0, 2]\nout = [0, 1]\n", "") +
    '\n[[entity]]\nname = "bell"\nposition = [2, 0, 2]\n\n[[voice]]\nname = "chime"\nentity = "bell"\nfrequency = 880\ngain_db = -120\n');
  check(!fs.readFileSync(patch, "utf8").includes("drone"), "the test's edit left the drone in");
  await oscsend(oscPort, "/patch/reload", "");
  await waitFor("the reload's controls", () => page.evaluate(() =>
    document.querySelector('[data-address="/scene/bell/position"]') && document.querySelector('[data-address="/voice/chime/frequency"]') &&
    !document.querySelector('[data-address="/scene/drone/position"]') && !document.querySelector('[data-address="/mapping/0/in"]')), 10000);
  const after = await page.evaluate(() => [window.marker, window.versorPage.builds]);
  check(after[0] === 1 && after[1] > builds, "the page was reloaded rather than rebuilt: " + after);
  const nodes2 = treeNodes(JSON.parse(await curl(a.url + "/")));
  await waitFor("a control for each node after the reload", () => page.evaluate((n) => document.querySelectorAll("#controls .control").length === n, nodes2.size));
  step(`reloaded: bell and chime added, drone and mapping 0 removed (${nodes2.size} controls), the page not reloaded`);

  // the server stopped (the recording written) and another started on the same ports: the page comes back
  check((await a.stop()) === 0, "versor run did not exit 0: " + a.stderr);
  await waitFor("the page to see the server gone", () => page.evaluate(() => !window.versorPage.connected));
  b = new Server(versor, otherPatch, { oscPort, queryPort: a.queryPort });
  await b.start();
  await waitFor("the page rebuilt from the new server", () => page.evaluate(() =>
    window.versorPage.connected && document.querySelector('[data-address="/voice/hum/frequency"]') && !document.querySelector('[data-address="/scene/bell/position"]')), 10000);
  check(await page.evaluate(() => window.marker === 1), "the page was reloaded across the restart");
  const nodes3 = treeNodes(JSON.parse(await curl(b.url + "/")));
  await waitFor("a control for each node of the new server", () => page.evaluate((n) => document.querySelectorAll("#controls .control").length === n, nodes3.size));
  step(`server restarted: the page reconnected and rebuilt (${nodes3.size} controls)`);
  check((await b.stop()) === 0, "the second versor run did not exit 0: " + b.stderr);

  // the latencies, from the recording: every onset after 20 ms of silence
  const wav = readWav(take);
  const gap = Math.round(wav.rate * 0.02);
  const onsets = [];
  let quiet = gap;
  for (let i = 0; i < wav.channels[0].length; ++i) {
    const loud = wav.channels.some((c) => Math.abs(c[i]) > 1e-3);
    if (loud && quiet >= gap) onsets.push(i);
    quiet = loud ? 0 : quiet + 1;
  }
  check(onsets.length >= 1 + moves, "the recording has " + onsets.length + " onsets, not " + (1 + moves));
  const lat = rises.map((t, k) => ((onsets[k + 1] - onsets[0]) / wav.rate) * 1000 - (t - Tc));
  step("slider → heard (ms, to within the block after): " + lat.map((x) => x.toFixed(1)).join(" ") + "; median " + median(lat).toFixed(1));
  // The server maps a timetag to the block it renders next, so the calibration lands up to a block after
  // its wall time: a change is heard between `lat` and `lat` + one block after it was made.
  const block = (256 / wav.rate) * 1000;
  if (lateBlocks === 0)
    check(lat.every((x) => x > -block - 1), "an onset more than a block before its change (the calibration is off): " + lat);
  else
    step(lateBlocks + " audio blocks came late while the slider moved: the onsets' lower bound is not checked");
  check(median(lat) + block <= 20, "a slider's change took more than 20 ms to be heard: median " + median(lat) + " + a block");
  check(errors.length === 0, "the page had errors: " + errors.join("; "));
  console.log("web.page: passed");
} finally {
  if (browser) await browser.close();
  await a.stop();
  if (b) await b.stop();
  fs.rmSync(dir, { recursive: true, force: true });
}
