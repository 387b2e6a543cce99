// Drives grafika serve's page in a real browser (Debian's chromium through playwright-core):
// `node explorer.mjs URL SHOTS_DIR`. Every figure's page loads without a console error and is
// photographed (SHOTS_DIR/explorer-KIND.png); on the line page an endpoint is dragged with the
// mouse, and the trace table, the picture and the URL must change. Prints one JSON line: the
// line's state after the drag and the pixels the page drew, which the Rust test compares with
// `grafika raster line` for the same input. Exits 1 on any failure.
import { chromium } from "playwright-core";

const [url, shots] = process.argv.slice(2);
const executablePath = process.env.CHROMIUM || "/usr/bin/chromium";
const fail = (why) => { console.error(why); process.exit(1); };

const browser = await chromium.launch({ executablePath, args: ["--no-sandbox", "--disable-gpu"] });
try {
  const page = await browser.newPage({ viewport: { width: 1300, height: 780 } });
  const errors = [];
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(String(e)));
  const settled = () => page.waitForFunction(() => window.explorerReady === true);
  for (const kind of ["line", "circle", "ellipse", "polygon", "thick", "clip", "clippoly", "scene"]) {
    await page.goto(url);
    await settled();
    await page.selectOption("#kind", kind);
    await page.waitForFunction((k) => window.explorerReady && window.explorerState.kind === k, kind);
    const rows = await page.locator("#trace tr[data-i]").count();
    const drawn = await page.evaluate(() => window.explorerData.pixels.length);
    if (kind === "thick" ? drawn === 0 : rows === 0) fail(`${kind}: nothing shown`);
    if (kind === "scene") {
      // the picture is on the canvas: not all one colour
      const colours = await page.evaluate(() => {
        const d = document.querySelector("#grid").getContext("2d").getImageData(0, 0, 320, 240).data;
        const seen = new Set();
        for (let i = 0; i < d.length; i += 4) seen.add(d[i] + "," + d[i + 1] + "," + d[i + 2]);
        return seen.size;
      });
      if (colours < 10) fail(`scene: ${colours} colours on the canvas`);
    }
    await page.screenshot({ path: `${shots}/explorer-${kind}.png` });
  }
  if (errors.length) fail(`console errors: ${errors.join(" | ")}`);

  // The line page: drag the end (27, 12) to (20, 25).
  await page.goto(url);
  await settled();
  const before = await page.evaluate(() => ({
    table: document.querySelector("#trace").innerText,
    picture: document.querySelector("#grid").toDataURL(),
    hash: location.hash,
  }));
  const box = await page.locator("#grid").boundingBox();
  const at = (x, y) => [box.x + x * 20 + 10, box.y + (31 - y) * 20 + 10];
  await page.mouse.move(...at(27, 12));
  await page.mouse.down();
  for (let k = 1; k <= 10; k++) await page.mouse.move(...at(27 - (7 * k) / 10, 12 + (13 * k) / 10));
  await page.mouse.up();
  await page.waitForFunction(() => window.explorerReady && window.explorerState.p.x1 === 20 && window.explorerState.p.y1 === 25);
  const after = await page.evaluate(() => ({
    table: document.querySelector("#trace").innerText,
    picture: document.querySelector("#grid").toDataURL(),
    hash: location.hash,
    state: window.explorerState,
    pixels: window.explorerData.pixels,
  }));
  if (after.table === before.table) fail("the trace table did not change");
  if (after.picture === before.picture) fail("the picture did not change");
  if (after.hash === before.hash) fail("the URL did not change");
  // The URL encodes the view: opened again, it shows the same state.
  const again = await browser.newPage();
  await again.goto(url + after.hash);
  await again.waitForFunction(() => window.explorerReady === true);
  const reopened = await again.evaluate(() => window.explorerState);
  if (JSON.stringify(reopened) !== JSON.stringify(after.state)) fail("the URL does not bring the view back");
  // Side by side: the midpoint circle against the polar one; the differences the page counts
  // are those of the two answers.
  await page.goto(url);
  await settled();
  await page.selectOption("#kind", "circle");
  await page.waitForFunction(() => window.explorerReady && window.explorerState.kind === "circle");
  await page.selectOption("#versus", "polar");
  await page.waitForFunction(() => window.explorerReady && window.explorerCompare !== null);
  const counted = await page.evaluate(() => window.explorerCompare);
  const p = (await page.evaluate(() => window.explorerState)).p;
  const ask = async (alg) => (await (await fetch(`${url}api/raster/circle?xc=${p.xc}&yc=${p.yc}&r=${p.r}&algorithm=${alg}`)).json()).pixels.map(String);
  const [mid, polar] = [new Set(await ask("midpoint")), new Set(await ask("polar"))];
  const onlyA = [...mid].filter((k) => !polar.has(k)).length, onlyB = [...polar].filter((k) => !mid.has(k)).length;
  if (counted.onlyA !== onlyA || counted.onlyB !== onlyB) fail(`compare: ${JSON.stringify(counted)} vs ${onlyA}, ${onlyB}`);
  if (onlyA + onlyB === 0) fail("the two circles should differ somewhere");
  await page.screenshot({ path: `${shots}/explorer-compare.png` });
  if (errors.length) fail(`console errors: ${errors.join(" | ")}`);
  console.log(JSON.stringify({ state: after.state, pixels: after.pixels }));
} finally {
  await browser.close();
}
