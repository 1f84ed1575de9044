// The OSCQuery tree (docs/osc.md, OSCQuery) as the page's list of nodes: each with the kind of control it
// gets (by its types, ranges and access), its group (entity, voice, mapping, ...) and its label.

// Every node of the tree (a container that is not a node itself is left out), in address order.
export function nodesOf(tree) {
  const out = [];
  const walk = (n) => {
    if (!n || typeof n !== "object") return;
    const isNode = typeof n.FULL_PATH === "string" && (n.ACCESS > 0 || "TYPE" in n);
    if (isNode) out.push(nodeOf(n));
    if (n.CONTENTS && typeof n.CONTENTS === "object") for (const k of Object.keys(n.CONTENTS).sort()) walk(n.CONTENTS[k]);
  };
  walk(tree);
  out.sort((a, b) => (a.address < b.address ? -1 : a.address > b.address ? 1 : 0));
  return out;
}

function nodeOf(n) {
  const types = typeof n.TYPE === "string" ? n.TYPE : "";
  const ranges = Array.isArray(n.RANGE) ? n.RANGE : [];
  const node = {
    address: n.FULL_PATH,
    types,
    access: n.ACCESS | 0,
    value: Array.isArray(n.VALUE) ? n.VALUE : null,
    // per argument: {min, max} (±Infinity when open), or {vals: [...]}
    ranges: [...types].map((_, i) => {
      const r = ranges[i];
      if (r && Array.isArray(r.VALS)) return { vals: r.VALS.map(String) };
      return {
        min: r && typeof r.MIN === "number" ? r.MIN : -Infinity,
        max: r && typeof r.MAX === "number" ? r.MAX : Infinity,
      };
    }),
    units: Array.isArray(n.UNIT) ? n.UNIT.map(String) : [],
    description: typeof n.DESCRIPTION === "string" ? n.DESCRIPTION : "",
  };
  node.kind = kindOf(node);
  node.signature = JSON.stringify([types, node.access, n.RANGE ?? null, n.UNIT ?? null, node.description]);
  return node;
}

const finite = (r) => r && Number.isFinite(r.min) && Number.isFinite(r.max) && r.max > r.min;

// A slider is exponential when its range is positive and spans two decades or more (a frequency, a
// scale factor): equal travel is then an equal ratio, as the ear and the eye take them.
export function exponential(r) {
  return finite(r) && r.min > 0 && r.max / r.min >= 100;
}

function kindOf(n) {
  const t = n.types;
  const writes = (n.access & 2) !== 0;
  if (!writes) return "readout";
  if (t === "") return "button";
  if (n.access === 2 && t !== "T") return "form"; // a command with arguments: filled in, then sent
  if (t === "ffff" && n.address.endsWith("/orientation")) return "rotor";
  if (t === "ffffffff" && n.address.endsWith("/pose")) return "pose";
  if (t === "fff" && n.address.endsWith("/position")) return "position";
  if (t === "ff" && finite(n.ranges[0]) && finite(n.ranges[1])) return "xy";
  if (t === "T") return "toggle";
  if (t === "i" && n.ranges[0].min === 0 && n.ranges[0].max === 1) return "toggle";
  if ((t === "f" || t === "i") && finite(n.ranges[0])) return "slider";
  if (t === "f" || t === "i") return "number";
  if (t === "s" && n.ranges[0] && n.ranges[0].vals) return "choice";
  if (t === "s") return "text";
  return "fields";
}

// The group of an address and its label within it: /scene/<entity>/..., /voice/<voice>/...,
// /mapping/<k>/..., /adm/obj/<k>/..., /output/..., the navigation's /mx ... /halt, and the server's own.
const navigation = new Set(["/mx", "/my", "/mz", "/tx", "/ty", "/tz", "/home", "/halt"]);

export function groupOf(address) {
  const p = address.split("/").filter((s) => s !== "");
  const rest = (k) => p.slice(k).join("/") || p[p.length - 1];
  if (p[0] === "scene" && p.length >= 2) return { key: "scene/" + p[1], title: p[1], kind: "entity", order: 0, label: rest(2) };
  if (p[0] === "voice" && p.length >= 2) return { key: "voice/" + p[1], title: p[1], kind: "voice", order: 1, label: rest(2) };
  if (p[0] === "mapping" && p.length >= 2) return { key: "mapping/" + p[1], title: "mapping " + p[1], kind: "mapping", order: 2, label: rest(2) };
  if (p[0] === "output") return { key: "output", title: "output", kind: "output", order: 3, label: rest(1) };
  if (navigation.has(address)) return { key: "navigation", title: "navigation", kind: "navigation", order: 4, label: rest(0) };
  if (p[0] === "adm" && p.length >= 3) return { key: "adm/" + p[2], title: "ADM-OSC object " + p[2], kind: "adm", order: 5, label: rest(3) };
  return { key: "server", title: "patch and server", kind: "server", order: 6, label: address };
}

// The page's groups: the patch's layout ({controls: [{address, label, group}]}) when it gives one, else
// every node by groupOf. Returns {groups: [{key, title, kind, items: [{node, label}]}], missing: [address]}.
export function arrange(nodes, layout, generated) {
  const byAddress = new Map(nodes.map((n) => [n.address, n]));
  const groups = new Map();
  const add = (key, title, kind, order, item) => {
    if (!groups.has(key)) groups.set(key, { key, title, kind, order, items: [] });
    groups.get(key).items.push(item);
  };
  const missing = [];
  if (!generated && layout && Array.isArray(layout.controls)) {
    let order = 0;
    for (const c of layout.controls) {
      const node = byAddress.get(c.address);
      if (!node) {
        missing.push(c.address);
        continue;
      }
      const title = typeof c.group === "string" ? c.group : "page";
      add("page/" + title, title, "page", order++, { node, label: typeof c.label === "string" ? c.label : groupOf(c.address).label });
    }
    return { groups: [...groups.values()], missing };
  }
  for (const node of nodes) {
    const g = groupOf(node.address);
    add(g.key, g.title, g.kind, g.order, { node, label: g.label });
  }
  const list = [...groups.values()];
  list.sort((a, b) => a.order - b.order || (a.key < b.key ? -1 : a.key > b.key ? 1 : 0));
  return { groups: list, missing };
}
