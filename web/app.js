// The page (docs/browser.md): the OSCQuery tree of the server that serves it, one control per node, values
// kept live over the WebSocket (LISTEN), changes sent back as OSC over the same socket; rebuilt when the
// tree changes (PATH_ADDED, PATH_REMOVED, PATH_CHANGED) and when the server comes back after a restart.
import { decodePacket, encodeBundle, encodeMessage, ntp } from "./osc.js";
import { arrange, nodesOf } from "./tree.js";
import { makeControl } from "./controls.js";
import { Meters, SceneView } from "./view.js";

const $ = (id) => document.getElementById(id);

// What the page did and when, for people and for the tests (tests/web): times in ms since the page's start.
const stats = {
  builds: 0,
  built: null, // the first build's end: every control made, with the tree's values
  interactive: null, // the first screenful of controls drawn, the page taking input
  valued: null, // the first build's every readable control has had its value
  connected: false,
  controls: 0,
  received: 0,
  applied: 0,
  fails: [],
  inputs: [], // [address, wall-clock ms when the change was sent, the values]
  input(address, values) {
    this.inputs.push([address, performance.timeOrigin + performance.now(), values]);
    if (this.inputs.length > 1000) this.inputs.shift();
  },
};
window.versorPage = stats;

let ws = null;
let nodes = new Map(); // address → node
let controls = new Map(); // address → control
let layout = {};
let generated = false; // the generated layout asked for although the patch names one
let waitingFor = new Set(); // readable controls of the first build that have no value yet
const pending = new Map(); // address → values, applied at the next frame
const view = new SceneView($("scene"));
const meters = new Meters($("meters"));
let backoff = 250;
let refreshing = null;

function say(text, kind = "") {
  const s = $("state");
  s.textContent = text;
  s.className = kind;
}

function send(address, args) {
  if (!ws || ws.readyState !== WebSocket.OPEN) return false;
  ws.send(encodeMessage(address, args));
  return true;
}
// A message at a wall-clock time (Unix ms): a bundle with its NTP timetag, applied at that sample.
function sendAt(ms, address, args) {
  if (!ws || ws.readyState !== WebSocket.OPEN) return false;
  ws.send(encodeBundle(ntp(ms), [encodeMessage(address, args)]));
  return true;
}
// for the console and the tests: versor.send("/voice/tone/frequency", [["f", 330]])
window.versor = { send, sendAt };

function text(command, data) {
  if (ws && ws.readyState === WebSocket.OPEN) ws.send(JSON.stringify({ COMMAND: command, DATA: data }));
}

async function fetchJson(path) {
  const r = await fetch(path, { headers: { Accept: "application/json" }, cache: "no-store" });
  if (!r.ok) throw new Error(path + ": HTTP " + r.status);
  return r.json();
}

// The tree and the layout read again; controls of nodes that did not change kept (with their values),
// the others made; LISTEN for the new, IGNORE for the gone. A first build is made a screenful at a time
// (the page answers and draws in between), so that a large tree's first controls come at once.
let building = null;
let again = false;
async function rebuild() {
  if (building) {
    again = true; // a change while building: once more after this one
    return building;
  }
  building = (async () => {
    do {
      again = false;
      await build();
    } while (again);
  })();
  try {
    await building;
  } finally {
    building = null;
  }
}

const CHUNK = 60; // controls made between two frames on a first build

async function build() {
  const [tree, lay] = await Promise.all([fetchJson("/"), fetchJson("/web/layout.json").catch(() => ({}))]);
  layout = lay || {};
  const fresh = new Map(nodesOf(tree).map((n) => [n.address, n]));
  for (const [address, c] of controls) {
    const n = fresh.get(address);
    if (!n || n.signature !== c.node.signature) {
      if ((c.node.access & 1) && c.node.types) text("IGNORE", address);
      controls.delete(address);
    }
  }
  nodes = fresh;
  const first = controls.size === 0;
  const { groups, missing } = arrange([...nodes.values()], layout, generated);
  document.title = (typeof layout.title === "string" && layout.title ? layout.title + " — " : "") + "versor";
  $("title").textContent = typeof layout.title === "string" ? layout.title : "";
  $("layout").hidden = !Array.isArray(layout.controls);
  $("layout").textContent = generated ? "the patch's page" : "all controls";
  // what the layout names that the tree has not: said, not hidden
  const warn = $("missing");
  warn.textContent = missing.length ? "not in the address space: " + missing.join(", ") : "";
  warn.hidden = missing.length === 0;
  view.sounding = new Set(Array.isArray(layout.sounding) ? layout.sounding.map(String) : []);
  view.keep(new Set([...nodes.keys()].map((a) => (/^\/scene\/([^/]+)\//.exec(a) || [])[1]).filter(Boolean)));

  const root = $("controls");
  const cells = [];
  const sections = groups.map((g) => {
    const box = document.createElement("details");
    box.open = true;
    box.className = "group " + g.kind;
    box.dataset.group = g.key;
    const title = document.createElement("summary");
    title.textContent = g.title;
    const grid = document.createElement("div");
    grid.className = "grid";
    box.append(title, grid);
    for (const item of g.items) cells.push([grid, item]);
    return box;
  });
  const listen = (c) => {
    if (!((c.node.access & 1) && c.node.types)) return;
    if (stats.valued === null) waitingFor.add(c.node.address);
    text("LISTEN", c.node.address);
  };
  const fill = (from, to) => {
    for (let i = from; i < to; ++i) {
      const [grid, { node, label }] = cells[i];
      let c = controls.get(node.address);
      if (!c) {
        c = makeControl(node, label, send, stats);
        controls.set(node.address, c);
        listen(c);
      }
      grid.append(c.el);
    }
  };
  if (!first) {
    fill(0, cells.length);
    root.replaceChildren(...sections);
  } else {
    root.replaceChildren(...sections);
    for (let i = 0; i < cells.length; i += CHUNK) {
      fill(i, Math.min(cells.length, i + CHUNK));
      if (i === 0 && stats.interactive === null)
        // interactive: the first screenful drawn with the tree's values, and input taken
        requestAnimationFrame(() => setTimeout(() => (stats.interactive = performance.now())));
      if (i + CHUNK < cells.length) await new Promise((r) => setTimeout(r));
    }
  }
  // positions and orientations left out of a patch's layout still followed (the scene view draws them)
  for (const n of nodes.values())
    if (!controls.has(n.address) && /^\/scene\/[^/]+\/(position|orientation)$/.test(n.address) && (n.access & 1))
      text("LISTEN", n.address);
  stats.controls = controls.size;
  stats.builds += 1;
  if (stats.built === null) {
    stats.built = performance.now();
    if (waitingFor.size === 0) stats.valued = stats.built;
  }
}

function refreshSoon() {
  if (refreshing) return;
  refreshing = setTimeout(async () => {
    refreshing = null;
    try {
      await rebuild();
    } catch (e) {
      say("cannot read the tree: " + e.message, "bad");
    }
  }, 50);
}

function onMessage(m) {
  if (m.address === "/status.reply") return meters.status(m.args);
  if (m.address === "/meters") return meters.meters(m.args);
  if (m.address === "/fail") {
    stats.fails.push(m.args.map(String));
    if (m.args[0] === "/notify") return; // this server streams no meters to a WebSocket client
    return toast(m.args.map(String).join(" "));
  }
  if (m.address === "/done" || m.address === "/synced" || m.address === "/get.reply") return;
  pending.set(m.address, m.args);
}

let toastTimer = null;
function toast(message) {
  const t = $("toast");
  t.textContent = message;
  t.hidden = false;
  clearTimeout(toastTimer);
  toastTimer = setTimeout(() => (t.hidden = true), 4000);
}

// Values are applied once a frame, however many arrive: the page keeps up with a busy server.
function frame() {
  for (const [address, values] of pending) {
    view.value(address, values);
    const c = controls.get(address);
    if (c) {
      c.set(values);
      stats.applied += 1;
      if (waitingFor.delete(address) && waitingFor.size === 0 && stats.valued === null && stats.built !== null)
        stats.valued = performance.now();
    }
  }
  pending.clear();
  view.draw();
  requestAnimationFrame(frame);
}

function connect() {
  say("connecting…");
  // the page's own socket (/web/): the server bundles each frame's values into one message
  const socket = new WebSocket("ws://" + location.host + "/web/");
  socket.binaryType = "arraybuffer";
  ws = socket;
  socket.onopen = async () => {
    backoff = 250;
    stats.connected = true;
    say("connected", "good");
    controls = new Map(); // a new connection knows nothing yet: every control made and listened again
    try {
      await rebuild();
    } catch (e) {
      say("cannot read the tree: " + e.message, "bad");
    }
    send("/notify", [["i", 1]]); // the state stream's meters, where the server streams them over a WebSocket
  };
  socket.onmessage = (e) => {
    if (typeof e.data === "string") {
      let j;
      try {
        j = JSON.parse(e.data);
      } catch {
        return;
      }
      if (j && /^PATH_(ADDED|REMOVED|CHANGED)$/.test(j.COMMAND)) refreshSoon();
      return;
    }
    stats.received += 1;
    try {
      for (const m of decodePacket(e.data)) onMessage(m);
    } catch (err) {
      toast("a packet from the server the page cannot read: " + err.message);
    }
  };
  socket.onclose = () => {
    if (ws !== socket) return;
    stats.connected = false;
    say("no server: trying again", "bad");
    setTimeout(connect, backoff);
    backoff = Math.min(2000, backoff * 2);
  };
}

$("layout").addEventListener("click", () => {
  generated = !generated;
  refreshSoon();
});
setInterval(() => {
  if (!document.hidden) send("/status", []);
}, 250);
requestAnimationFrame(frame);
connect();
