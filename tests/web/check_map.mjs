// The map viewer of an `lx map` folder, checked in a real browser (Debian's
// chromium, driven by playwright-core from tools/web). scripts/test-web.sh
// serves the folder and runs this; it can also be run by hand:
//   node tests/web/check_map.mjs --map DIR --url http://127.0.0.1:PORT/ --screenshot OUT.png
// What it checks, in order (any failure: a message on stderr and exit 1):
//   - map.json follows the contract (format, version, sizes, cells) and every
//     tile of the map's rectangle exists at every zoom, on disk;
//   - the page loads with no failed request, no HTTP status >= 400, no page
//     error and no console error, at any point of what follows;
//   - window.LX_MAP (map-data.js) is map.json;
//   - at the first view, zoomed in with the + button, at max_zoom and panned,
//     every visible tile of the rectangle is loaded, and some tile has colour;
//   - the grid has a rectangle per cell and the doors layer a marker per door;
//     the layers control turns the grid off and on again;
//   - the mouse over a cell's centre shows that cell's label in #hover; a click
//     there opens #panel with its label, grid, references, lights and command;
//   - a click on a door marker opens a popup naming its destination;
//   - a screenshot of the whole map, a cell selected;
//   - index.html opened from disk (file://, no server) shows its tiles too.
// On success it prints a JSON summary on stdout.
import fs from 'node:fs';
import path from 'node:path';
import {createRequire} from 'node:module';
import {parseArgs, isDeepStrictEqual} from 'node:util';

const require = createRequire(new URL('../../tools/web/package.json', import.meta.url));
const {chromium} = require('playwright-core');

const t0 = Date.now();
const {values: args} = parseArgs({options: {
  map: {type: 'string'},          // the lx map output folder (for map.json and the tiles)
  url: {type: 'string'},          // where that folder is served
  screenshot: {type: 'string'},   // the PNG to write
  chromium: {type: 'string', default: process.env.LX_CHROMIUM || '/usr/bin/chromium'},
  timeout: {type: 'string', default: '15000'},  // ms, per wait
}});

class CheckError extends Error {}
// What the page did wrong (failed requests, errors), as it happens; a failure
// of any check prints them too, since they are often its cause.
const problems = [];
function check(ok, message) {
  if (!ok) throw new CheckError(message);
}

// --- map.json, on disk -------------------------------------------------------

function readMap(dir) {
  const file = path.join(dir, 'map.json');
  check(fs.existsSync(file), `${file} does not exist`);
  const m = JSON.parse(fs.readFileSync(file, 'utf8'));
  check(m.format === 'lxengine-map' && m.version === 1,
    `map.json: format/version are ${JSON.stringify(m.format)}/${m.version}, want "lxengine-map"/1`);
  for (const key of ['tile_size', 'px_per_cell', 'min_zoom', 'max_zoom'])
    check(Number.isInteger(m[key]), `map.json: ${key} is ${JSON.stringify(m[key])}, want an integer`);
  check(Array.isArray(m.size) && m.size.length === 2 && m.size.every((v) => v > 0),
    `map.json: size is ${JSON.stringify(m.size)}, want [width, height]`);
  check(Math.max(...m.size) <= m.tile_size * 2 ** m.max_zoom,
    `map.json: size ${m.size} does not fit the ${2 ** m.max_zoom} tiles of zoom ${m.max_zoom}`);
  check(Array.isArray(m.cells) && m.cells.length > 0, 'map.json: no cells');
  for (const c of m.cells) {
    const where = `map.json: cell ${JSON.stringify(c.label ?? c.grid)}`;
    for (const key of ['label', 'command'])
      check(typeof c[key] === 'string' && c[key] !== '', `${where}: ${key} missing`);
    check(Array.isArray(c.grid) && c.grid.length === 2, `${where}: grid is ${JSON.stringify(c.grid)}`);
    check(Array.isArray(c.rect) && c.rect.length === 4 && c.rect[0] < c.rect[2] && c.rect[1] < c.rect[3] &&
      c.rect[0] >= 0 && c.rect[1] >= 0 && c.rect[2] <= m.size[0] && c.rect[3] <= m.size[1],
      `${where}: rect ${JSON.stringify(c.rect)} is not a rectangle inside size ${JSON.stringify(m.size)}`);
    for (const key of ['references', 'lights'])
      check(Number.isInteger(c[key]), `${where}: ${key} is ${JSON.stringify(c[key])}`);
    for (const d of c.doors || []) {
      check(typeof d.to === 'string' && Array.isArray(d.px) && d.px.length === 2,
        `${where}: door ${JSON.stringify(d)} lacks "to" or "px": [x, y]`);
    }
  }
  // Every tile inside the rectangle, at every zoom: the viewer asks for any of
  // them, so a missing one is a 404 waiting for the right pan.
  let tiles = 0;
  for (let z = m.min_zoom; z <= m.max_zoom; z++) {
    const span = m.tile_size * 2 ** (m.max_zoom - z);  // max-zoom pixels per tile
    for (let x = 0; x < Math.ceil(m.size[0] / span); x++) {
      for (let y = 0; y < Math.ceil(m.size[1] / span); y++) {
        const tile = path.join(dir, 'tiles', String(z), String(x), `${y}.png`);
        check(fs.existsSync(tile), `tile ${z}/${x}/${y} is missing: ${tile}`);
        tiles++;
      }
    }
  }
  return {m, tiles};
}

// --- in the page ------------------------------------------------------------

// Runs action, then waits for the map's next moveend (zoom and pan animations
// end with one). A map that does not move is not an error here: the tile
// check that follows says whether the view is right.
async function moved(page, action) {
  await page.evaluate(() => {
    window.__lxMoved = new Promise((resolve) => {
      window.lxmap.map.once('moveend', () => resolve(true));
      setTimeout(() => resolve(false), 5000);
    });
  });
  await action();
  await page.evaluate(() => window.__lxMoved);
}

// Waits until every tile the view needs is loaded, and returns what it saw.
// pixels: also count the non-transparent pixels of the tiles (not from
// file://, where a page may not read its images back).
async function waitTiles(page, timeout, when, pixels = true) {
  try {
    await page.waitForFunction((pixels) => {
      const {map, tiles, data} = window.lxmap;
      if (map._animatingZoom || tiles.isLoading()) return false;
      // The tiles the view needs: those of the rectangle inside the viewport,
      // at the zoom the tiles come from (max_zoom when over-zoomed).
      const zoom = map.getZoom();
      const z = Math.min(zoom, data.max_zoom);
      const span = data.tile_size * 2 ** (zoom - z);        // screen px per tile
      const k = 2 ** (zoom - data.max_zoom);                 // screen px per max-zoom px
      const view = map.getPixelBounds();
      const l = Math.max(view.min.x, 0), t = Math.max(view.min.y, 0);
      const r = Math.min(view.max.x, data.size[0] * k), b = Math.min(view.max.y, data.size[1] * k);
      const imgs = [...document.querySelectorAll('#map img.leaflet-tile')];
      const loaded = new Set(imgs.filter((i) => i.complete && i.naturalWidth === data.tile_size &&
        i.classList.contains('leaflet-tile-loaded')).map((i) => new URL(i.src).pathname.replace(/^.*\/tiles\//, '')));
      const need = [];
      for (let x = Math.floor(l / span); x < Math.ceil(r / span); x++)
        for (let y = Math.floor(t / span); y < Math.ceil(b / span); y++) need.push(`${z}/${x}/${y}.png`);
      if (!need.length || !need.every((n) => loaded.has(n))) return false;
      if (!pixels) {
        window.__lxTiles = {zoom, tile_zoom: z, tiles: need, opaque_px: null};
        return true;
      }
      // Some colour in what is shown: a map of transparent tiles is no map.
      const canvas = document.createElement('canvas');
      canvas.width = canvas.height = data.tile_size;
      const g = canvas.getContext('2d', {willReadFrequently: true});
      let opaque = 0;
      for (const img of imgs.filter((i) => loaded.has(new URL(i.src).pathname.replace(/^.*\/tiles\//, '')))) {
        g.clearRect(0, 0, canvas.width, canvas.height);
        g.drawImage(img, 0, 0);
        const px = g.getImageData(0, 0, canvas.width, canvas.height).data;
        for (let i = 3; i < px.length; i += 4) if (px[i] > 0) opaque++;
      }
      window.__lxTiles = {zoom, tile_zoom: z, tiles: need, opaque_px: opaque};
      return true;
    }, pixels, {timeout, polling: 100});
  } catch (e) {
    const seen = await page.evaluate(() => [...document.querySelectorAll('#map img.leaflet-tile')]
      .map((i) => `${new URL(i.src).pathname} complete=${i.complete} w=${i.naturalWidth}`)).catch(() => []);
    throw new CheckError(`${when}: the visible tiles did not all load within ${timeout} ms; tiles in the page:\n  ` +
      seen.join('\n  '));
  }
  const seen = await page.evaluate(() => window.__lxTiles);
  check(!pixels || seen.opaque_px > 0, `${when}: every visible tile (${seen.tiles.join(', ')}) is fully transparent`);
  return seen;
}

// A point of the cell, in max-zoom pixels, away from its doors (a click on a
// door opens the door's popup, not the cell's panel).
function clickPoint(cell) {
  const [l, t, r, b] = cell.rect;
  const doors = (cell.doors || []).map((d) => d.px);
  let best = null;
  for (const [fx, fy] of [[0.5, 0.5], [0.25, 0.25], [0.75, 0.25], [0.25, 0.75], [0.75, 0.75]]) {
    const p = [l + (r - l) * fx, t + (b - t) * fy];
    const d = Math.min(Infinity, ...doors.map((q) => Math.hypot(q[0] - p[0], q[1] - p[1])));
    if (!best || d > best.d) best = {p, d};
    if (d > (r - l) / 8) break;  // the centre, unless a door is near it
  }
  return best.p;
}

async function hoverAndClick(page, cell, timeout) {
  const [px, py] = clickPoint(cell);
  const at = await page.evaluate(([x, y]) => window.lxmap.clientPoint(x, y), [px, py]);
  await page.mouse.move(at.x - 20, at.y - 20);
  await page.mouse.move(at.x, at.y, {steps: 4});
  try {
    await page.waitForFunction((label) => document.getElementById('hover').textContent === label,
      cell.label, {timeout});
  } catch {
    const got = await page.textContent('#hover');
    throw new CheckError(`hover over ${JSON.stringify(cell.label)} at client (${at.x}, ${at.y}): ` +
      `#hover says ${JSON.stringify(got)}`);
  }
  check(await page.isVisible('#hover'), '#hover holds the label but is not visible');
  await page.mouse.click(at.x, at.y);
  try {
    await page.waitForSelector('#panel', {state: 'visible', timeout});
  } catch {
    throw new CheckError(`a click on ${JSON.stringify(cell.label)} did not show #panel`);
  }
  const panel = await page.evaluate(() => {
    const text = (id) => document.getElementById(id)?.textContent ?? null;
    return {
      text: text('panel'), label: text('panel-label'), grid: text('panel-grid'),
      references: text('panel-references'), lights: text('panel-lights'),
      command: text('panel-command'), commandTag: document.getElementById('panel-command')?.tagName,
    };
  });
  const want = {
    label: cell.label, grid: `${cell.grid[0]}, ${cell.grid[1]}`, references: String(cell.references),
    lights: String(cell.lights), command: cell.command, commandTag: 'CODE',
  };
  for (const [key, value] of Object.entries(want))
    check(panel[key] === value, `#panel after a click on ${JSON.stringify(cell.label)}: ${key} is ` +
      `${JSON.stringify(panel[key])}, want ${JSON.stringify(value)}`);
  for (const s of [cell.label, cell.command]) check(panel.text.includes(s), `#panel does not contain ${JSON.stringify(s)}`);
  return {at: [px, py], panel};
}

async function main() {
  check(args.map && args.url && args.screenshot,
    'usage: node tests/web/check_map.mjs --map DIR --url http://127.0.0.1:PORT/ --screenshot OUT.png');
  check(fs.existsSync(args.chromium), `no browser at ${args.chromium} (install Debian's chromium, or set LX_CHROMIUM)`);
  const timeout = Number(args.timeout);
  const {m, tiles: tilesOnDisk} = readMap(args.map);
  const url = new URL('index.html', args.url.endsWith('/') ? args.url : args.url + '/').href;

  // --no-sandbox: CI runs as root. --disable-dev-shm-usage: a container's
  // /dev/shm is often too small for chromium.
  const browser = await chromium.launch({
    executablePath: args.chromium, headless: true, args: ['--no-sandbox', '--disable-dev-shm-usage'],
  });
  try {
    const page = await browser.newPage({viewport: {width: 1280, height: 800}});
    let requests = 0, aborted = 0;
    page.on('request', () => requests++);
    page.on('requestfailed', (r) => {
      // Leaflet cancels the tiles of a zoom level it leaves before they load:
      // the page's own choice, not a failure of the folder or the server.
      if (r.failure()?.errorText === 'net::ERR_ABORTED' && /\/tiles\//.test(r.url())) aborted++;
      else problems.push(`request failed: ${r.url()} (${r.failure()?.errorText})`);
    });
    page.on('response', (r) => { if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`); });
    page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
    page.on('console', (msg) => { if (msg.type() === 'error') problems.push(`console error: ${msg.text()}`); });
    const clean = (when) => check(problems.length === 0, `${when}: the page had problems`);

    await page.goto(url, {waitUntil: 'load', timeout});
    clean(`loading ${url}`);
    check(await page.evaluate(() => !!window.lxmap), `${url}: window.lxmap is not set (did lxmap.js run?)`);
    check(isDeepStrictEqual(await page.evaluate(() => window.LX_MAP), m),
      'window.LX_MAP (map-data.js) differs from map.json');

    const zooms = [];
    zooms.push(await waitTiles(page, timeout, 'first view'));
    clean('first view');

    const counts = await page.evaluate(() => ({
      grid: window.lxmap.grid.getLayers().length, doors: window.lxmap.doors.getLayers().length,
    }));
    const doorCount = m.cells.reduce((n, c) => n + (c.doors || []).length, 0);
    check(counts.grid === m.cells.length, `the grid has ${counts.grid} rectangles for ${m.cells.length} cells`);
    check(counts.doors === doorCount, `the doors layer has ${counts.doors} markers for ${doorCount} doors`);

    // The layers control turns the grid off and on.
    await page.hover('.leaflet-control-layers');
    const gridBox = page.getByLabel('Cell grid');
    for (const want of [false, true]) {
      await gridBox.click();
      const on = await page.evaluate(() => window.lxmap.map.hasLayer(window.lxmap.grid));
      check(on === want, `the layers control's "Cell grid" did not turn the grid ${want ? 'on' : 'off'}`);
    }
    await page.mouse.move(640, 790);

    // Zoom in with the + button; then every tile level, from min_zoom up to
    // max_zoom, where the hover and the click happen.
    const first = zooms[0].zoom;
    const maxMapZoom = await page.evaluate(() => window.lxmap.map.getMaxZoom());
    check(first < maxMapZoom, `the first view is already at the map's largest zoom ${maxMapZoom}`);
    await moved(page, () => page.click('.leaflet-control-zoom-in'));
    zooms.push(await waitTiles(page, timeout, `zoomed in with + from ${first}`));
    check(zooms[1].zoom === first + 1, `the + button went from zoom ${first} to ${zooms[1].zoom}`);
    for (let z = m.min_zoom; z <= m.max_zoom; z++) {
      await moved(page, () => page.evaluate((z) => window.lxmap.map.setZoom(z), z));
      zooms.push(await waitTiles(page, timeout, `zoom ${z}`));
      check(zooms.at(-1).zoom === z, `map.setZoom(${z}) left the map at zoom ${zooms.at(-1).zoom}`);
    }
    clean('zooming');

    // The cell to hover and click: the one with the most references.
    const cell = m.cells.reduce((a, c) => (c.references > a.references ? c : a));
    const target = clickPoint(cell);
    await moved(page, () => page.evaluate(([x, y]) =>
      window.lxmap.map.panTo(window.lxmap.toLatLng(x, y)), target));
    zooms.push(await waitTiles(page, timeout, `panned to ${cell.label}`));
    const hovered = await hoverAndClick(page, cell, timeout);
    clean(`hovering and clicking ${cell.label}`);

    // A door: its popup names where it leads, and the panel stays.
    let door = null;
    const withDoor = m.cells.find((c) => (c.doors || []).length);
    if (withDoor) {
      const d = withDoor.doors[0];
      await moved(page, () => page.evaluate(([x, y]) =>
        window.lxmap.map.panTo(window.lxmap.toLatLng(x, y)), d.px));
      await waitTiles(page, timeout, `panned to door ${d.id}`);
      const at = await page.evaluate(([x, y]) => window.lxmap.clientPoint(x, y), d.px);
      await page.mouse.click(at.x, at.y);
      try {
        await page.waitForSelector('.leaflet-popup-content', {state: 'visible', timeout});
      } catch {
        throw new CheckError(`a click on door ${d.id} at client (${at.x}, ${at.y}) opened no popup`);
      }
      const text = await page.textContent('.leaflet-popup-content');
      check(text.includes(d.to), `door ${d.id}'s popup says ${JSON.stringify(text)}, not its destination ${JSON.stringify(d.to)}`);
      check(await page.textContent('#panel-label') === cell.label, 'a click on a door changed the panel');
      await page.evaluate(() => window.lxmap.map.closePopup());
      door = {id: d.id, to: d.to, popup: text};
      clean(`clicking door ${d.id}`);
    }

    // The screenshot: the whole map, the cell hovered and selected; the map
    // kept left of the panel (top right, 300 px wide) so that it shows.
    await moved(page, () => page.evaluate(() =>
      window.lxmap.map.fitBounds(window.lxmap.tiles.options.bounds, {paddingBottomRight: [330, 0]})));
    await waitTiles(page, timeout, 'back to the whole map');
    await hoverAndClick(page, cell, timeout);
    fs.mkdirSync(path.dirname(path.resolve(args.screenshot)), {recursive: true});
    await page.screenshot({path: args.screenshot});
    clean('the screenshot');

    // The folder straight from disk, as a person opens index.html: the page
    // must come up with its tiles, with no server (map-data.js, not a fetch).
    // (The same page: a new one costs chromium more than a second.)
    const fileUrl = 'file://' + path.resolve(args.map, 'index.html');
    await page.goto(fileUrl, {waitUntil: 'load', timeout});
    check(await page.evaluate(() => !!window.lxmap), `${fileUrl}: window.lxmap is not set`);
    const fromFile = await waitTiles(page, timeout, fileUrl, false);
    clean(fileUrl);

    console.log(JSON.stringify({
      ok: true, url, cells: m.cells.length, doors: doorCount, tiles_on_disk: tilesOnDisk,
      views: zooms.map((z) => ({zoom: z.zoom, tile_zoom: z.tile_zoom, tiles: z.tiles.length})),
      hovered: cell.label, clicked_at_px: hovered.at, panel_command: hovered.panel.command, door,
      file_url_tiles: fromFile.tiles.length, requests, aborted_tile_requests: aborted, browser: `chromium ${browser.version()}`,
      screenshot: args.screenshot, seconds: (Date.now() - t0) / 1000,
    }, null, 2));
  } finally {
    await browser.close();
  }
}

main().catch((e) => {
  console.error(`check_map: FAILED: ${e instanceof CheckError ? e.message : e.stack || e}`);
  if (problems.length) console.error(`check_map: and the page:\n  ${problems.join('\n  ')}`);
  process.exit(1);
});
