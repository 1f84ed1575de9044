// The screenshots of docs/browser.md, taken by hand (not a test: a live page is never the same twice):
// `versor run patches/twist_line.toml --headless --audio none` in headless Chromium, on a desktop's and a
// phone's screen, after two seconds of the rider's motion (its trail in the scene view).
//
//     node tests/web/screenshot.mjs build/app/versor patches/twist_line.toml docs/figures
import fs from "node:fs";
import path from "node:path";
import { chromium, freePort, importPuppeteer, scratch, Server, waitFor } from "./support.mjs";

const [versor, patch, out] = process.argv.slice(2);
const dir = scratch("web-shot");
const puppeteer = await importPuppeteer();
const server = await new Server(versor, patch, { oscPort: await freePort() }).start();
const browser = await chromium(puppeteer, dir);
try {
  for (const [name, view] of [["browser.png", { width: 1280, height: 860 }], ["browser_phone.png", { width: 390, height: 844, isMobile: true, hasTouch: true, deviceScaleFactor: 1 }]]) {
    const page = await browser.newPage();
    await page.setViewport(view);
    await page.goto(server.url + "/web/", { waitUntil: "load" });
    await waitFor("the values", () => page.evaluate(() => window.versorPage.valued !== null), 10000);
    await new Promise((r) => setTimeout(r, 2500));
    await page.screenshot({ path: path.join(out, name) });
    console.log("wrote " + path.join(out, name));
    await page.close();
  }
} finally {
  await browser.close();
  await server.stop();
  fs.rmSync(dir, { recursive: true, force: true });
}
