// One control per node (tree.js chose its kind): slider (linear or exponential), toggle, button, choice,
// text, number, XY pad, position (a pad seen from above and a height), rotor and pose (a ball dragged
// round), fields (one input per argument), form (a command's arguments, then sent), readout. Every name
// and value is put in the page as text (textContent, attributes), never as HTML.
import { exponential } from "./tree.js";
import { motor, mul, normalise, quatOf, rotate, rotorOf, translation, turn } from "./rotor.js";

const STEPS = 1000; // a slider's travel

function h(tag, props = {}, ...children) {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(props)) {
    if (k === "class") el.className = v;
    else if (k === "text") el.textContent = v;
    else el.setAttribute(k, v);
  }
  for (const c of children) el.append(c);
  return el;
}

export function format(x) {
  if (typeof x !== "number") return String(x);
  if (!Number.isFinite(x)) return String(x);
  const a = Math.abs(x);
  if (a !== 0 && (a >= 1e5 || a < 1e-3)) return x.toExponential(2);
  return String(Number(x.toPrecision(4)));
}

const tagOf = (t) => (t === "i" ? "i" : t === "s" ? "s" : t === "T" ? "T" : "f");
const argsOf = (types, values) => [...types].map((t, i) => (t === "T" ? [values[i] ? "T" : "F"] : [tagOf(t), values[i]]));

// The slider's position (0 … STEPS) of a value, and back.
function toSlider(r, v) {
  const u = exponential(r) ? Math.log(v / r.min) / Math.log(r.max / r.min) : (v - r.min) / (r.max - r.min);
  return Math.round(Math.min(1, Math.max(0, u)) * STEPS);
}
function fromSlider(r, s, integer) {
  const u = s / STEPS;
  let v = exponential(r) ? r.min * Math.pow(r.max / r.min, u) : r.min + u * (r.max - r.min);
  if (integer) v = Math.round(v);
  return Math.min(r.max, Math.max(r.min, v));
}

// The parts every control shares: the root (data-address, data-kind), the label (its address and
// description as the tooltip), the value shown; `held` while the user's hand is on it (values from the
// server wait until it is let go and the echoes of the changes it sent are past, so that the control does
// not jump under the finger).
function frame(node, label) {
  const root = h("div", { class: "control " + node.kind, "data-address": node.address, "data-kind": node.kind });
  const tip = node.address + (node.description ? " — " + node.description : "") + (node.units.length ? " (" + node.units.join(", ") + ")" : "");
  const name = h("span", { class: "name", title: tip, text: label });
  const shown = h("output", { class: "value" });
  root.append(h("div", { class: "head" }, name, shown));
  const c = { el: root, node, shown, held: false, pending: null, values: node.value ? [...node.value] : null, quiet: 0, timer: null };
  c.hold = () => (c.held = true);
  c.release = () => {
    c.held = false;
    c.later();
  };
  // the server's value once the hand is off and the echoes of its own changes are past
  c.later = () => {
    clearTimeout(c.timer);
    const wait = c.quiet - performance.now();
    if (wait > 0) c.timer = setTimeout(c.later, wait);
    else if (!c.held && c.pending) {
      const p = c.pending;
      c.pending = null;
      c.set(p);
    }
  };
  root.addEventListener("pointerdown", c.hold);
  root.addEventListener("pointerup", c.release);
  root.addEventListener("pointercancel", c.release);
  root.addEventListener("focusout", c.release);
  return c;
}

function showValues(c, values) {
  const u = c.node.units.length === 1 && c.node.units[0] ? " " + c.node.units[0] : "";
  c.shown.textContent = values ? values.map(format).join(" ") + u : "";
}

const ECHO = 300; // ms after a change sent in which the server's values are its echoes, not news

export function makeControl(node, label, sendAny, stats) {
  const c = frame(node, label);
  const send = (address, args) => {
    c.quiet = performance.now() + ECHO;
    return sendAny(address, args);
  };
  const make = builders[node.kind] || builders.readout;
  const apply = make(c, send, stats);
  c.set = (values) => {
    if (c.held || performance.now() < c.quiet) {
      c.pending = values;
      c.later();
      return;
    }
    c.values = values;
    showValues(c, values);
    apply(values);
  };
  if (c.values) c.set(c.values);
  return c;
}

const builders = {
  readout() {
    return () => {};
  },

  button(c, send) {
    const b = h("button", { type: "button", text: "send" });
    b.addEventListener("click", () => send(c.node.address, []));
    c.el.append(b);
    return () => {};
  },

  slider(c, send, stats) {
    const r = c.node.ranges[0];
    const integer = c.node.types === "i";
    const s = h("input", { type: "range", min: "0", max: String(STEPS), step: "1" });
    s.addEventListener("input", () => {
      const v = fromSlider(r, Number(s.value), integer);
      showValues(c, [v]);
      c.values = [v];
      stats.input(c.node.address, [v]);
      send(c.node.address, [[integer ? "i" : "f", v]]);
    });
    c.el.append(s);
    if (exponential(r)) c.el.classList.add("exponential");
    return (values) => (s.value = String(toSlider(r, values[0])));
  },

  number(c, send) {
    const integer = c.node.types === "i";
    const n = h("input", { type: "number", step: integer ? "1" : "any" });
    n.addEventListener("change", () => send(c.node.address, [[integer ? "i" : "f", Number(n.value)]]));
    c.el.append(n);
    return (values) => {
      if (document.activeElement !== n) n.value = String(values[0]);
    };
  },

  toggle(c, send) {
    const t = h("input", { type: "checkbox" });
    t.addEventListener("change", () => send(c.node.address, [c.node.types === "T" ? [t.checked ? "T" : "F"] : ["i", t.checked ? 1 : 0]]));
    c.el.append(h("label", { class: "switch" }, t, h("span")));
    return (values) => (t.checked = Boolean(values[0]));
  },

  choice(c, send) {
    const s = h("select");
    for (const v of c.node.ranges[0].vals) s.append(h("option", { value: v, text: v }));
    s.addEventListener("change", () => send(c.node.address, [["s", s.value]]));
    c.el.append(s);
    return (values) => (s.value = String(values[0]));
  },

  text(c, send) {
    const t = h("input", { type: "text" });
    t.addEventListener("change", () => send(c.node.address, [["s", t.value]]));
    c.el.append(t);
    return (values) => {
      if (document.activeElement !== t) t.value = String(values[0]);
    };
  },

  // One input per argument; a change sends them all (the node takes its arguments together).
  fields(c, send) {
    const inputs = fieldInputs(c.node);
    const row = h("div", { class: "fields" }, ...inputs.map((f) => f.el));
    const now = () => inputs.map((f) => f.get());
    for (const f of inputs) f.el.addEventListener("change", () => send(c.node.address, argsOf(c.node.types, now())));
    c.el.append(row);
    return (values) => inputs.forEach((f, i) => f.put(values[i]));
  },

  // A command with arguments: filled in, then sent.
  form(c, send) {
    const inputs = fieldInputs(c.node);
    const b = h("button", { type: "button", text: "send" });
    b.addEventListener("click", () => {
      const values = inputs.map((f) => f.get());
      // a trailing empty text ends the argument list (a command's shorter form, e.g. /entity/new's sss)
      let n = values.length;
      while (n > 0 && inputs[n - 1].empty()) --n;
      send(c.node.address, argsOf(c.node.types.slice(0, n), values.slice(0, n)));
    });
    c.el.append(h("div", { class: "fields" }, ...inputs.map((f) => f.el), b));
    return () => {};
  },

  xy(c, send, stats) {
    const [rx, ry] = c.node.ranges;
    const p = pad(c, (u, v) => {
      const vals = [rx.min + u * (rx.max - rx.min), ry.min + (1 - v) * (ry.max - ry.min)];
      showValues(c, vals);
      stats.input(c.node.address, vals);
      send(c.node.address, argsOf("ff", vals));
    });
    return (values) => p.put((values[0] - rx.min) / (rx.max - rx.min), 1 - (values[1] - ry.min) / (ry.max - ry.min));
  },

  // Seen from above as the scene view is: x to the right, z down the page (toward the listener); the
  // height y on a slider below. The pad spans ±SPAN m (or the range, if smaller).
  position(c, send, stats) {
    const span = (r) => Math.min(10, Math.max(Math.abs(r.min), Math.abs(r.max)));
    const sx = span(c.node.ranges[0]),
      sy = span(c.node.ranges[1]),
      sz = span(c.node.ranges[2]);
    let now = c.values ? [...c.values] : [0, 0, 0];
    const push = () => {
      showValues(c, now);
      stats.input(c.node.address, now);
      send(c.node.address, argsOf("fff", now));
    };
    const p = pad(c, (u, v) => {
      now = [(2 * u - 1) * sx, now[1], (2 * v - 1) * sz];
      push();
    });
    const y = h("input", { type: "range", min: "0", max: String(STEPS), step: "1", class: "height", title: "height (y)" });
    y.addEventListener("input", () => {
      now = [now[0], (Number(y.value) / STEPS * 2 - 1) * sy, now[2]];
      push();
    });
    c.el.append(y);
    return (values) => {
      now = [...values];
      p.put((values[0] / sx + 1) / 2, (values[2] / sz + 1) / 2);
      y.value = String(Math.round(((values[1] / sy + 1) / 2) * STEPS));
    };
  },

  rotor(c, send, stats) {
    const ball = rotorBall(c, (q) => {
      const r = rotorOf(q);
      showValues(c, r);
      stats.input(c.node.address, r);
      send(c.node.address, argsOf("ffff", r));
    });
    return (values) => ball.put(normalise(quatOf(values)));
  },

  // A pose's rotor turned by the ball, its translation kept.
  pose(c, send, stats) {
    let t = [0, 0, 0];
    const ball = rotorBall(c, (q) => {
      const m = motor(rotorOf(q), t);
      showValues(c, m);
      stats.input(c.node.address, m);
      send(c.node.address, argsOf("ffffffff", m));
    });
    return (values) => {
      t = translation(values);
      ball.put(normalise(quatOf(values)));
    };
  },
};

// The inputs of a multi-argument node: a number for each number, a text for each string.
function fieldInputs(node) {
  return [...node.types].map((t, i) => {
    const r = node.ranges[i] || {};
    if (t === "s") {
      const el = h("input", { type: "text", placeholder: "s" });
      return { el, get: () => el.value, put: (v) => (el.value = String(v)), empty: () => el.value === "" };
    }
    if (t === "T") {
      const el = h("input", { type: "checkbox" });
      return { el, get: () => el.checked, put: (v) => (el.checked = Boolean(v)), empty: () => false };
    }
    const el = h("input", { type: "number", step: t === "i" ? "1" : "any", placeholder: t });
    if (Number.isFinite(r.min)) el.min = String(r.min);
    if (Number.isFinite(r.max)) el.max = String(r.max);
    return {
      el,
      get: () => Number(el.value),
      put: (v) => {
        if (document.activeElement !== el) el.value = String(Number(Number(v).toPrecision(6)));
      },
      empty: () => el.value === "",
    };
  });
}

// A square the finger or the mouse drags a dot in; moved(u, v) with u, v in 0 … 1 (v down).
function pad(c, moved) {
  const area = h("div", { class: "pad" });
  const dot = h("div", { class: "dot" });
  area.append(dot);
  c.el.append(area);
  const put = (u, v) => {
    dot.style.left = (Math.min(1, Math.max(0, u)) * 100).toFixed(2) + "%";
    dot.style.top = (Math.min(1, Math.max(0, v)) * 100).toFixed(2) + "%";
  };
  const at = (e) => {
    const b = area.getBoundingClientRect();
    const u = Math.min(1, Math.max(0, (e.clientX - b.left) / b.width));
    const v = Math.min(1, Math.max(0, (e.clientY - b.top) / b.height));
    put(u, v);
    moved(u, v);
  };
  area.addEventListener("pointerdown", (e) => {
    area.setPointerCapture(e.pointerId);
    at(e);
  });
  area.addEventListener("pointermove", (e) => {
    if (area.hasPointerCapture(e.pointerId)) at(e);
  });
  return { put };
}

// A ball with the turned axes drawn on it (x red, y green, z blue; seen from +z, y up); a drag turns it
// about the axis across the drag, in the viewer's axes, by the drag's length.
function rotorBall(c, turned) {
  const size = 120;
  const canvas = h("canvas", { class: "ball", width: String(size), height: String(size) });
  c.el.append(canvas);
  let q = [1, 0, 0, 0];
  const draw = () => {
    const g = canvas.getContext("2d");
    if (!g) return;
    const r = size / 2 - 6;
    g.clearRect(0, 0, size, size);
    g.strokeStyle = "#556";
    g.beginPath();
    g.arc(size / 2, size / 2, r, 0, 2 * Math.PI);
    g.stroke();
    const axes = [
      [[1, 0, 0], "#e55"],
      [[0, 1, 0], "#5c5"],
      [[0, 0, 1], "#59f"],
    ].map(([v, col]) => [rotate(q, v), col]);
    axes.sort((a, b) => a[0][2] - b[0][2]); // the far ones first
    for (const [v, col] of axes) {
      g.strokeStyle = col;
      g.globalAlpha = v[2] < 0 ? 0.45 : 1;
      g.lineWidth = 3;
      g.beginPath();
      g.moveTo(size / 2, size / 2);
      g.lineTo(size / 2 + v[0] * r, size / 2 - v[1] * r);
      g.stroke();
    }
    g.globalAlpha = 1;
  };
  let last = null;
  canvas.addEventListener("pointerdown", (e) => {
    canvas.setPointerCapture(e.pointerId);
    last = [e.clientX, e.clientY];
  });
  canvas.addEventListener("pointermove", (e) => {
    if (!last || !canvas.hasPointerCapture(e.pointerId)) return;
    const dx = e.clientX - last[0],
      dy = e.clientY - last[1];
    last = [e.clientX, e.clientY];
    const d = Math.hypot(dx, dy);
    if (d === 0) return;
    q = normalise(mul(turn([dy / d, dx / d, 0], d * 0.02), q));
    draw();
    turned(q);
  });
  canvas.addEventListener("pointerup", () => (last = null));
  draw();
  return {
    put: (p) => {
      q = p;
      draw();
    },
  };
}
