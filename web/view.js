// The Scene seen from above (x to the right, z down the page, so ahead of an unturned listener, −z, is up)
// with the trails of the sounding entities and the listener's facing; and the meters: DSP load, deadline
// misses, xruns, voices, clients (from /status.reply) and each output channel's level (/meters, when the
// server streams it to this client).
import { quatOf, rotate } from "./rotor.js";
import { format } from "./controls.js";

const TRAIL = 90; // positions kept per entity (1.5 s at 60 frames a second)

export class SceneView {
  constructor(canvas) {
    this.canvas = canvas;
    this.entities = new Map(); // name → {position, trail: [[x, z]...]}
    this.listener = { position: [0, 0, 0], q: [1, 0, 0, 0] };
    this.sounding = new Set();
    this.extent = 5;
    this.dirty = true;
  }

  // A pose or position of /scene/<name>/position or .../orientation.
  value(address, values) {
    const m = /^\/scene\/([^/]+)\/(position|orientation)$/.exec(address);
    if (!m) return false;
    const [, name, what] = m;
    if (name === "listener") {
      if (what === "position") this.listener.position = values;
      else this.listener.q = quatOf(values);
    } else if (what === "position") {
      let e = this.entities.get(name);
      if (!e) this.entities.set(name, (e = { position: values, trail: [] }));
      e.position = values;
      e.trail.push([values[0], values[2]]);
      if (e.trail.length > TRAIL) e.trail.shift();
    }
    this.dirty = true;
    return true;
  }

  // After a reload: only the entities that are still there.
  keep(names) {
    for (const n of [...this.entities.keys()]) if (!names.has(n)) this.entities.delete(n);
    this.dirty = true;
  }

  draw() {
    if (!this.dirty) return;
    this.dirty = false;
    const c = this.canvas;
    const w = c.clientWidth || 300,
      hgt = c.clientHeight || 300;
    if (c.width !== w || c.height !== hgt) (c.width = w), (c.height = hgt);
    const g = c.getContext("2d");
    if (!g) return;
    let far = 5;
    for (const e of this.entities.values()) far = Math.max(far, Math.abs(e.position[0]), Math.abs(e.position[2]));
    far = Math.max(far, Math.abs(this.listener.position[0]), Math.abs(this.listener.position[2]));
    this.extent += (far * 1.2 - this.extent) * 0.1; // the view widens and narrows smoothly
    const s = Math.min(w, hgt) / 2 / this.extent;
    const X = (x) => w / 2 + x * s,
      Z = (z) => hgt / 2 + z * s;
    g.clearRect(0, 0, w, hgt);
    g.strokeStyle = "#2a2f3a";
    g.lineWidth = 1;
    for (let m = -Math.floor(this.extent); m <= this.extent; ++m) {
      g.beginPath();
      g.moveTo(X(m), 0), g.lineTo(X(m), hgt);
      g.moveTo(0, Z(m)), g.lineTo(w, Z(m));
      g.stroke();
    }
    for (const [name, e] of this.entities) {
      const sounding = this.sounding.has(name);
      g.strokeStyle = sounding ? "rgba(255, 180, 60, 0.5)" : "rgba(150, 160, 180, 0.3)";
      g.beginPath();
      e.trail.forEach(([x, z], i) => (i ? g.lineTo(X(x), Z(z)) : g.moveTo(X(x), Z(z))));
      g.stroke();
      g.fillStyle = sounding ? "#ffb43c" : "#8892a6";
      g.beginPath();
      g.arc(X(e.position[0]), Z(e.position[2]), sounding ? 6 : 4, 0, 2 * Math.PI);
      g.fill();
      g.fillStyle = "#cdd3df";
      g.font = "11px sans-serif";
      g.fillText(name, X(e.position[0]) + 8, Z(e.position[2]) - 6); // canvas text: never HTML
    }
    // the listener: a triangle along its facing (its −z turned), in the ground plane
    const L = this.listener;
    const f = rotate(L.q, [0, 0, -1]);
    const a = Math.atan2(f[2], f[0]);
    const lx = X(L.position[0]),
      lz = Z(L.position[2]);
    g.fillStyle = "#6cf";
    g.beginPath();
    g.moveTo(lx + Math.cos(a) * 12, lz + Math.sin(a) * 12);
    g.lineTo(lx + Math.cos(a + 2.5) * 8, lz + Math.sin(a + 2.5) * 8);
    g.lineTo(lx + Math.cos(a - 2.5) * 8, lz + Math.sin(a - 2.5) * 8);
    g.closePath();
    g.fill();
  }
}

export class Meters {
  constructor(root) {
    this.root = root;
    this.fields = new Map();
    for (const [key, label] of [
      ["load", "DSP load"],
      ["peak", "peak"],
      ["misses", "deadline misses"],
      ["xruns", "xruns"],
      ["voices", "voices"],
      ["clients", "clients"],
    ]) {
      const v = document.createElement("output");
      v.dataset.meter = key;
      const d = document.createElement("div");
      d.className = "meter";
      const l = document.createElement("span");
      l.textContent = label;
      d.append(l, v);
      root.append(d);
      this.fields.set(key, v);
    }
    this.levels = document.createElement("div");
    this.levels.className = "levels";
    root.append(this.levels);
    this.bars = [];
  }

  // /status.reply: voices, entities, average load %, peak %, deadline misses, xruns, rate, received,
  // rejected, late, clients, version (docs/osc.md, Replies).
  status(a) {
    const set = (k, v) => (this.fields.get(k).textContent = v);
    set("voices", String(a[0]));
    set("load", format(a[2]) + " %");
    set("peak", format(a[3]) + " %");
    set("misses", String(a[4]));
    set("xruns", String(a[5]));
    set("clients", String(a[10]));
  }

  // /meters: average load, peak load, then each output channel's peak (linear).
  meters(a) {
    const peaks = a.slice(2);
    while (this.bars.length < peaks.length) {
      const b = document.createElement("div");
      b.className = "bar";
      b.append(document.createElement("span"));
      this.levels.append(b);
      this.bars.push(b);
    }
    while (this.bars.length > peaks.length) this.bars.pop().remove();
    peaks.forEach((p, i) => {
      const db = 20 * Math.log10(Math.max(1e-6, p));
      const u = Math.min(1, Math.max(0, (db + 60) / 60));
      this.bars[i].firstChild.style.height = (u * 100).toFixed(1) + "%";
      this.bars[i].title = "channel " + (i + 1) + ": " + format(db) + " dBFS";
    });
  }
}
