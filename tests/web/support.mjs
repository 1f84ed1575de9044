// The browser tests' helpers: `versor run` as a process (started on free ports, its banner awaited, always
// stopped by SIGTERM), Debian's Chromium driven by puppeteer-core, and the real peers: curl for OSCQuery,
// oscsend (liblo-tools) and python3-liblo for OSC.
import { execFile, spawn } from "node:child_process";
import dgram from "node:dgram";
import fs from "node:fs";
import net from "node:net";
import os from "node:os";
import path from "node:path";
import { promisify } from "node:util";

const run = promisify(execFile);

export function fail(why) {
  throw new Error(why);
}

export function check(ok, why) {
  if (!ok) fail(why);
}

// A folder of this process's own (the pid in its name), removed at the end.
export function scratch(tag) {
  const dir = path.join(os.tmpdir(), `versor-${tag}-${process.pid}`);
  fs.rmSync(dir, { recursive: true, force: true });
  fs.mkdirSync(dir, { recursive: true });
  return dir;
}

// A UDP and a TCP port both free now.
export async function freePort() {
  for (;;) {
    const port = await new Promise((resolve) => {
      const u = dgram.createSocket("udp4");
      u.bind(0, "127.0.0.1", () => {
        const p = u.address().port;
        u.close(() => resolve(p));
      });
    });
    const ok = await new Promise((resolve) => {
      const t = net.createServer();
      t.once("error", () => resolve(false));
      t.listen(port, "127.0.0.1", () => t.close(() => resolve(true)));
    });
    if (ok) return port;
  }
}

export class Server {
  // extra: more arguments of versor run
  constructor(versor, patch, { oscPort, queryPort = 0, extra = [] } = {}) {
    this.args = [patch, "--headless", "--audio", "none", "--quiet", "--osc-port", String(oscPort), "--oscquery-port",
      String(queryPort), "--no-mdns", ...extra];
    this.versor = versor;
    this.oscPort = oscPort;
  }

  async start() {
    this.proc = spawn(this.versor, ["run", ...this.args], { stdio: ["ignore", "pipe", "pipe"] });
    this.stderr = "";
    this.proc.stderr.on("data", (d) => (this.stderr += d));
    this.exited = new Promise((resolve) => this.proc.once("exit", (code, signal) => resolve({ code, signal })));
    const banner = await new Promise((resolve, reject) => {
      let out = "";
      const timer = setTimeout(() => reject(new Error("versor run did not start in 15 s: " + out + this.stderr)), 15000);
      this.proc.stdout.on("data", (d) => {
        out += d;
        if (out.includes("\n")) {
          clearTimeout(timer);
          resolve(out.split("\n")[0]);
        }
      });
      this.proc.once("exit", () => {
        clearTimeout(timer);
        reject(new Error("versor run exited: " + out + this.stderr));
      });
    });
    const m = /OSCQuery on http\+ws [0-9.]+:([0-9]+)/.exec(banner);
    check(m, "no OSCQuery port in the banner: " + banner);
    this.queryPort = Number(m[1]);
    this.url = `http://127.0.0.1:${this.queryPort}`;
    return this;
  }

  // SIGTERM, and the exit awaited (SIGKILL after 15 s); the exit code returned.
  async stop() {
    if (!this.proc || this.proc.exitCode !== null || this.proc.signalCode !== null) return this.proc?.exitCode;
    this.proc.kill("SIGTERM");
    const timer = setTimeout(() => this.proc.kill("SIGKILL"), 15000);
    const { code } = await this.exited;
    clearTimeout(timer);
    return code;
  }
}

// curl's body of a GET (the OSCQuery server read by a client no one here wrote).
export async function curl(url) {
  const { stdout } = await run("curl", ["-sS", "--max-time", "5", url]);
  return stdout;
}

export async function oscsend(port, address, types, ...args) {
  await run("oscsend", ["127.0.0.1", String(port), address, ...(types ? [types] : []), ...args.map(String)]);
}

// python3-liblo: send one message; its first reply as [address, ...arguments] (a real OSC client's /fail).
export async function pythonReply(port, address, tag, value) {
  const script = `
import json, liblo, sys
s = liblo.Server(0)
got = []
s.add_method(None, None, lambda p, a: got.append((p, a)))
m = liblo.Message(sys.argv[2])
m.add((sys.argv[3], float(sys.argv[4]) if sys.argv[3] in "fd" else sys.argv[4]))
s.send(liblo.Address("127.0.0.1", int(sys.argv[1])), m)
for _ in range(100):
    s.recv(50)
    if got: break
print(json.dumps([got[0][0], *got[0][1]]) if got else "none")
`;
  const { stdout } = await run("/usr/bin/python3", ["-c", script, String(port), address, tag, String(value)]);
  return JSON.parse(stdout);
}

// The server's /status.reply (its fields as numbers, docs/osc.md), asked by Python's liblo over UDP.
export async function statusReply(port) {
  const script = `
import json, liblo, sys
s = liblo.Server(0)
got = []
s.add_method("/status.reply", None, lambda p, a: got.append(a))
s.send(liblo.Address("127.0.0.1", int(sys.argv[1])), "/status")
for _ in range(100):
    s.recv(50)
    if got: break
print(json.dumps(got[0] if got else None))
`;
  const { stdout } = await run("/usr/bin/python3", ["-c", script, String(port)]);
  const reply = JSON.parse(stdout);
  if (!reply) fail("no /status.reply from port " + port);
  return reply;
}

// Debian's Chromium, headless, as root in a container: no sandbox, no GPU, nothing fetched from the
// network on its own (without those flags it waits on the closed network), a profile of its own.
export async function chromium(puppeteer, dir) {
  return puppeteer.launch({
    executablePath: process.env.VERSOR_CHROMIUM || "/usr/bin/chromium",
    headless: true,
    userDataDir: path.join(dir, "chromium"),
    args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
      "--disable-component-update", "--disable-sync", "--disable-dev-shm-usage"],
    protocolTimeout: 30000,
  });
}

// puppeteer-core from tests/web/node_modules (npm ci, run by make deps), or a clear message.
export async function importPuppeteer() {
  try {
    return (await import("puppeteer-core")).default;
  } catch (e) {
    fail("puppeteer-core is not installed in tests/web (make deps runs npm ci there): " + e.message);
  }
}

export async function waitFor(what, test, ms = 5000) {
  const until = Date.now() + ms;
  for (;;) {
    const v = await test();
    if (v) return v;
    if (Date.now() > until) fail("timed out waiting for " + what);
    await new Promise((r) => setTimeout(r, 20));
  }
}

// Every node of an OSCQuery tree (a container that is not a node left out): the test's own reading of
// the proposal's JSON.
export function treeNodes(tree, out = new Map()) {
  if (tree.FULL_PATH && (tree.ACCESS > 0 || "TYPE" in tree)) out.set(tree.FULL_PATH, tree);
  for (const c of Object.values(tree.CONTENTS || {})) treeNodes(c, out);
  return out;
}

export function median(xs) {
  const s = [...xs].sort((a, b) => a - b);
  return s.length ? (s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2) : NaN;
}

// A WAV file's samples as floats, channel by channel (PCM 16/24/32 or IEEE float 32).
export function readWav(file) {
  const b = fs.readFileSync(file);
  check(b.toString("ascii", 0, 4) === "RIFF" && b.toString("ascii", 8, 12) === "WAVE", file + ": not a WAV file");
  let at = 12,
    fmt = null,
    data = null;
  while (at + 8 <= b.length) {
    const id = b.toString("ascii", at, at + 4),
      n = b.readUInt32LE(at + 4);
    if (id === "fmt ") {
      fmt = { format: b.readUInt16LE(at + 8), channels: b.readUInt16LE(at + 10), rate: b.readUInt32LE(at + 12), bits: b.readUInt16LE(at + 22) };
      if (fmt.format === 0xfffe) fmt.format = b.readUInt16LE(at + 8 + 24); // WAVE_FORMAT_EXTENSIBLE: its sub-format
    }
    if (id === "data") data = b.subarray(at + 8, at + 8 + n);
    at += 8 + n + (n & 1);
  }
  check(fmt && data, file + ": no fmt or data chunk");
  const width = fmt.bits / 8,
    frames = Math.floor(data.length / (width * fmt.channels));
  const channels = Array.from({ length: fmt.channels }, () => new Float32Array(frames));
  for (let i = 0; i < frames; ++i)
    for (let c = 0; c < fmt.channels; ++c) {
      const o = (i * fmt.channels + c) * width;
      let v;
      if (fmt.format === 3) v = data.readFloatLE(o);
      else if (width === 2) v = data.readInt16LE(o) / 32768;
      else if (width === 3) v = data.readIntLE(o, 3) / 8388608;
      else v = data.readInt32LE(o) / 2147483648;
      channels[c][i] = v;
    }
  return { rate: fmt.rate, channels };
}
