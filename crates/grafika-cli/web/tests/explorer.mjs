// Drives grafika serve's page in a real browser (Debian's chromium through playwright-core):
// `node explorer.mjs URL SHOTS_DIR`. Every page loads without a console error and is
// photographed (SHOTS_DIR/explorer-KIND.png). On every page with control points one is dragged
// with the mouse (on the projections page the house is turned by a drag), and the trace table,
// the picture and the URL must change; then the mouse goes over a row of the trace table, which
// must be marked, and the pixels the page marks for that step are recorded. On the scene page
// a drag orbits the camera, Roberts's hidden lines must draw another picture than the
// z-buffer, and Whitted's scene is compared with its ray-traced picture (the differing pixels
// counted). The URL must bring a view back, and the side-by-side mode must count the
// differences the API's answers have. No request may fail (HTTP 400 counts as an error).
// Prints one JSON line: for each page its state after the drag, the pixels the page drew, the
// hovered row and what the page marked for it — the Rust test compares them with what
// `grafika raster`, `grafika clip` and `grafika project` print for the same input. Exits 1 on
// any failure.
import { chromium } from "playwright-core";

const [url, shots] = process.argv.slice(2);
const executablePath = process.env.CHROMIUM || "/usr/bin/chromium";
const fail = (why) => { console.error(why); process.exit(1); };

// Each page: the control point dragged (grid cells, from → to), what the state must become,
// and the trace row hovered afterwards.
const pages = [
  { kind: "line", from: [27, 12], to: [20, 25], want: (p) => p.x1 === 20 && p.y1 === 25, row: 5 },
  { kind: "circle", from: [27, 16], to: [25, 16], want: (p) => p.r === 9, row: 3 },
  { kind: "ellipse", from: [29, 16], to: [26, 16], want: (p) => p.a === 10, row: 4 },
  { kind: "polygon", from: [20, 28], to: [22, 25], want: (p) => p.vertices === "3,3 28,6 22,25 12,14 5,24", row: 9 },
  { kind: "thick", from: [27, 19], to: [25, 12], want: (p) => p.x1 === 25 && p.y1 === 12 },
  { kind: "clip", from: [24, 20], to: [26, 22], want: (p) => p.window === "8,8,26,22", row: 1 },
  { kind: "clippoly", from: [29, 11], to: [27, 14], want: (p) => p.vertices === "4,4 27,14 15,29", row: 1 },
  { kind: "project", from: [10, 10], to: [14, 12], want: (p) => p.turn === 50 && p.tilt === 5, row: 3 },
  { kind: "scene" },
];

const browser = await chromium.launch({ executablePath, args: ["--no-sandbox", "--disable-gpu"] });
try {
  const page = await browser.newPage({ viewport: { width: 1300, height: 780 } });
  const errors = [];
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(String(e)));
  page.on("response", (r) => { if (r.status() >= 400) errors.push(`${r.status()} from ${r.url()}`); });
  const settled = () => page.waitForFunction(() => window.explorerReady === true);
  const view = () => page.evaluate(() => ({
    table: document.querySelector("#trace").innerText,
    picture: document.querySelector("#grid").toDataURL(),
    hash: location.hash,
    state: window.explorerState,
    data: window.explorerData,
  }));
  const results = {};
  for (const { kind, from, to, want, row } of pages) {
    await page.goto(url);
    await settled();
    await page.selectOption("#kind", kind);
    await page.waitForFunction((k) => window.explorerReady && window.explorerState.kind === k, kind);
    const rows = await page.locator("#trace tr[data-i]").count();
    const drawn = await page.evaluate(() => window.explorerData.pixels.length);
    if (kind === "thick" ? drawn === 0 : rows === 0) fail(`${kind}: nothing shown`);
    if (kind === "scene") {
      // the picture is on the canvas: not all one colour; another algorithm draws another one
      const colours = () => page.evaluate(() => {
        const d = document.querySelector("#grid").getContext("2d").getImageData(0, 0, 320, 240).data;
        const seen = new Set();
        for (let i = 0; i < d.length; i += 4) seen.add(d[i] + "," + d[i + 1] + "," + d[i + 2]);
        return seen.size;
      });
      if (await colours() < 10) fail(`scene: ${await colours()} colours on the canvas`);
      // A drag orbits the camera: 40 pixels across turn it 20 degrees.
      const before = await view();
      const box = await page.locator("#grid").boundingBox();
      await page.mouse.move(box.x + 200, box.y + 120);
      await page.mouse.down();
      for (let k = 1; k <= 10; k++) await page.mouse.move(box.x + 200 - 4 * k, box.y + 120);
      await page.mouse.up();
      await page.waitForFunction(() => window.explorerReady && window.explorerState.p.turn === 20);
      const orbited = await view();
      if (orbited.picture === before.picture) fail("scene: the orbit did not change the picture");
      if (orbited.hash === before.hash) fail("scene: the URL did not change");
      await page.selectOption("#algorithm", "roberts");
      await page.waitForFunction(() => window.explorerReady && window.explorerState.algorithm === "roberts");
      const after = await view();
      if (after.picture === orbited.picture || after.table === orbited.table) fail("scene: roberts draws the same as the z-buffer");
      await page.screenshot({ path: `${shots}/explorer-${kind}.png` });
      await page.selectOption("#algorithm", "z-buffer");
      await page.waitForFunction(() => window.explorerReady && window.explorerState.algorithm === "z-buffer");
      // Whitted's scene side by side with the ray tracer (its reflections and refraction):
      // the differing pixels are counted and marked.
      await page.fill("#p-scene", "whitted");
      await page.dispatchEvent("#p-scene", "change");
      await page.waitForFunction(() => window.explorerReady && window.explorerState.p.scene === "whitted");
      await page.selectOption("#versus", "ray-trace");
      await page.waitForFunction(() => window.explorerReady && window.explorerCompare !== null);
      results.scene = { state: await page.evaluate(() => window.explorerState), compare: await page.evaluate(() => window.explorerCompare) };
      await page.screenshot({ path: `${shots}/explorer-scene-compare.png` });
      continue;
    }
    // Drag the control point in ten steps.
    const before = await view();
    const box = await page.locator("#grid").boundingBox();
    const at = (x, y) => [box.x + x * 20 + 10, box.y + (31 - y) * 20 + 10];
    await page.mouse.move(...at(...from));
    await page.mouse.down();
    for (let k = 1; k <= 10; k++) {
      await page.mouse.move(...at(from[0] + ((to[0] - from[0]) * k) / 10, from[1] + ((to[1] - from[1]) * k) / 10));
    }
    await page.mouse.up();
    await page.waitForFunction((s) => window.explorerReady && eval(s)(window.explorerState.p), want.toString());
    const after = await view();
    if (after.picture === before.picture) fail(`${kind}: the picture did not change`);
    if (after.hash === before.hash) fail(`${kind}: the URL did not change`);
    if (kind !== "thick" && after.table === before.table) fail(`${kind}: the trace table did not change`);
    const result = { state: after.state, pixels: after.data.pixels, segment: after.data.segment ?? null, trace: after.data.trace };
    if (row !== undefined) {
      // The mouse over a row of the trace: the row is marked, and so are its step's pixels.
      const tr = page.locator("#trace tr[data-i]").nth(row);
      await tr.hover();
      if (!(await tr.getAttribute("class") || "").includes("hot")) fail(`${kind}: the row under the mouse is not marked`);
      const marked = await page.evaluate(() => ({ highlight: window.explorerHighlight, marks: window.explorerMarks }));
      Object.assign(result, { row, ...marked });
      const picture = await page.evaluate(() => document.querySelector("#grid").toDataURL());
      if (picture === after.picture) fail(`${kind}: hovering a trace row changed nothing on the grid`);
    }
    results[kind] = result;
    await page.screenshot({ path: `${shots}/explorer-${kind}.png` });
  }
  if (errors.length) fail(`console errors: ${errors.join(" | ")}`);

  // The URL encodes the view: opened again, it shows the same state.
  await page.goto(url);
  await settled();
  await page.selectOption("#kind", "polygon");
  await page.waitForFunction(() => window.explorerReady && window.explorerState.kind === "polygon");
  await page.selectOption("#algorithm", "nonzero");
  await page.waitForFunction(() => window.explorerReady && window.explorerState.algorithm === "nonzero");
  const shared = await view();
  const again = await browser.newPage();
  await again.goto(url + shared.hash);
  await again.waitForFunction(() => window.explorerReady === true);
  const reopened = await again.evaluate(() => window.explorerState);
  if (JSON.stringify(reopened) !== JSON.stringify(shared.state)) fail("the URL does not bring the view back");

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
  console.log(JSON.stringify(results));
} finally {
  await browser.close();
}
