// OSC 1.0 binary messages and bundles (opensoundcontrol.org, "The Open Sound Control 1.0 Specification"):
// an address and a type tag string, each a NUL-terminated string padded to 4 bytes, then the arguments
// big-endian (i int32, f float32, h int64, d float64, s string, b blob, T F N I no data). A bundle is
// "#bundle", a 64-bit NTP timetag and size-prefixed elements.

const enc = new TextEncoder();
const dec = new TextDecoder();

function pad4(n) {
  return (n + 3) & ~3;
}

// The bytes of an OSC string: UTF-8, NUL-terminated, padded to a multiple of 4.
function oscString(text) {
  const b = enc.encode(text);
  const out = new Uint8Array(pad4(b.length + 1));
  out.set(b);
  return out;
}

// A message: args is a list of [tag, value] (tag one of i f h d s T F N).
export function encodeMessage(address, args = []) {
  const parts = [oscString(address), oscString("," + args.map((a) => a[0]).join(""))];
  for (const [tag, v] of args) {
    if (tag === "i" || tag === "f") {
      const b = new DataView(new ArrayBuffer(4));
      if (tag === "i") b.setInt32(0, v, false);
      else b.setFloat32(0, v, false);
      parts.push(new Uint8Array(b.buffer));
    } else if (tag === "h" || tag === "d") {
      const b = new DataView(new ArrayBuffer(8));
      if (tag === "h") b.setBigInt64(0, BigInt(v), false);
      else b.setFloat64(0, v, false);
      parts.push(new Uint8Array(b.buffer));
    } else if (tag === "s") {
      parts.push(oscString(String(v)));
    } else if (!"TFNI".includes(tag)) {
      throw new Error("OSC: the type tag " + tag + " is not written by this page");
    }
  }
  return concat(parts);
}

// A bundle of messages at an NTP timetag (seconds since 1900 as [seconds, fraction of 2^32]).
export function encodeBundle(timetag, messages) {
  const head = new DataView(new ArrayBuffer(16));
  enc.encodeInto("#bundle", new Uint8Array(head.buffer));
  head.setUint32(8, timetag[0], false);
  head.setUint32(12, timetag[1], false);
  const parts = [new Uint8Array(head.buffer)];
  for (const m of messages) {
    const n = new DataView(new ArrayBuffer(4));
    n.setUint32(0, m.length, false);
    parts.push(new Uint8Array(n.buffer), m);
  }
  return concat(parts);
}

// Unix milliseconds as an NTP timetag.
export function ntp(ms) {
  const s = ms / 1000 + 2208988800;
  const whole = Math.floor(s);
  return [whole >>> 0, Math.floor((s - whole) * 4294967296) >>> 0];
}

function concat(parts) {
  const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}

function readString(view, at) {
  let end = at;
  while (end < view.byteLength && view.getUint8(end) !== 0) ++end;
  if (end >= view.byteLength) throw new Error("OSC: a string runs past the packet's end");
  const text = dec.decode(new Uint8Array(view.buffer, view.byteOffset + at, end - at));
  return [text, pad4(end + 1)];
}

// Every message of a packet (bundles opened, nested ones too) as {address, args: [values], tags}.
export function decodePacket(buffer, out = [], depth = 0) {
  const view = buffer instanceof DataView ? buffer : new DataView(buffer);
  if (depth > 8) throw new Error("OSC: bundles nested too deep");
  if (view.byteLength >= 16 && view.getUint8(0) === 0x23) {
    const [tag] = readString(view, 0);
    if (tag !== "#bundle") throw new Error("OSC: not a bundle: " + tag);
    let at = 16;
    while (at + 4 <= view.byteLength) {
      const n = view.getUint32(at, false);
      at += 4;
      if (at + n > view.byteLength) throw new Error("OSC: a bundle element runs past the packet's end");
      decodePacket(new DataView(view.buffer, view.byteOffset + at, n), out, depth + 1);
      at += n;
    }
    return out;
  }
  let [address, at] = readString(view, 0);
  let tags = ",";
  if (at < view.byteLength) [tags, at] = readString(view, at);
  const args = [];
  for (const t of tags.slice(1)) {
    if (t === "i") {
      args.push(view.getInt32(at, false));
      at += 4;
    } else if (t === "f") {
      args.push(view.getFloat32(at, false));
      at += 4;
    } else if (t === "h") {
      args.push(Number(view.getBigInt64(at, false)));
      at += 8;
    } else if (t === "d") {
      args.push(view.getFloat64(at, false));
      at += 8;
    } else if (t === "t") {
      args.push(view.getUint32(at, false) + view.getUint32(at + 4, false) / 4294967296);
      at += 8;
    } else if (t === "s" || t === "S") {
      let s;
      [s, at] = readString(view, at);
      args.push(s);
    } else if (t === "b") {
      const n = view.getUint32(at, false);
      args.push(new Uint8Array(view.buffer, view.byteOffset + at + 4, n));
      at += 4 + pad4(n);
    } else if (t === "T") args.push(true);
    else if (t === "F") args.push(false);
    else if (t === "N" || t === "I") args.push(null);
    else throw new Error("OSC: unknown type tag " + t);
  }
  out.push({ address, args, tags: tags.slice(1) });
  return out;
}
