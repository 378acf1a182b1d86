// The viewer of an `lx map` folder: the tiles under tiles/{z}/{x}/{y}.png,
// a cell grid, the hovered cell's name, a panel for the clicked cell and the
// doors to interiors. window.LX_MAP (map-data.js, written by lx) describes the
// map; its format is map.json's (format "lxengine-map", version 1).
//
// Coordinates: lx gives every position in pixels of the most detailed zoom
// level (max_zoom), origin at the top left. Leaflet's CRS.Simple maps such a
// pixel to a LatLng with map.unproject([x, y], max_zoom), so the two agree at
// every zoom without any scale of our own.
(function () {
  'use strict';

  const data = window.LX_MAP;
  if (!data || data.format !== 'lxengine-map' || data.version !== 1) {
    // Say so in the page rather than leave it blank; console.error also makes
    // tests/web/check_map.mjs fail.
    const message = 'lxmap: map-data.js is missing or is not an lxengine-map version 1';
    document.getElementById('hover').textContent = message;
    console.error(message);
    return;
  }

  const maxZoom = data.max_zoom;
  const [width, height] = data.size;

  // Beyond max_zoom Leaflet scales the max_zoom tiles up (maxNativeZoom), so
  // one can look closer at a cell without lx writing more tiles.
  const overZoom = 2;

  const map = L.map('map', {
    crs: L.CRS.Simple,
    minZoom: data.min_zoom,
    maxZoom: maxZoom + overZoom,
    zoomSnap: 1,
  });

  const toLatLng = (px, py) => map.unproject([px, py], maxZoom);
  const toPx = (latlng) => map.project(latlng, maxZoom);
  const rectBounds = (r) => L.latLngBounds(toLatLng(r[0], r[3]), toLatLng(r[2], r[1]));

  const bounds = rectBounds([0, 0, width, height]);

  const tiles = L.tileLayer('tiles/{z}/{x}/{y}.png', {
    tileSize: data.tile_size,
    noWrap: true,
    minZoom: data.min_zoom,
    maxNativeZoom: maxZoom,
    maxZoom: maxZoom + overZoom,
    // Only tiles inside the rectangle exist; bounds keeps Leaflet from asking
    // for the others (each would be a 404).
    bounds: bounds,
    attribution: data.light ? 'Light: ' + escapeHtml(data.light) : '',
  }).addTo(map);
  // A tile that fails to load is a bug in lx map's output, not something to
  // hide: say it where the test (and a person with the console open) sees it.
  tiles.on('tileerror', (e) => console.error('lxmap: tile failed to load: ' + e.tile.src));

  // Keep panning near the map: half a map's size of sea around it at most.
  map.setMaxBounds(bounds.pad(0.5));
  map.fitBounds(bounds);

  // Over-zoomed tiles are scaled; keep their pixels sharp instead of blurred,
  // since at that point one is looking at what lx rendered, pixel by pixel.
  map.on('zoomend', () => {
    map.getContainer().classList.toggle('lx-overzoom', map.getZoom() > maxZoom);
  });

  // --- cells --------------------------------------------------------------

  const cells = data.cells;

  // The cell under a max-zoom pixel, or null. A scan is fast enough for the
  // few thousand cells of the largest load orders, and assumes nothing about
  // how lx lays the cells out beyond their rects.
  function cellAt(px, py) {
    for (const cell of cells) {
      const r = cell.rect;
      if (px >= r[0] && px < r[2] && py >= r[1] && py < r[3]) return cell;
    }
    return null;
  }

  const cellCenter = (cell) => [(cell.rect[0] + cell.rect[2]) / 2, (cell.rect[1] + cell.rect[3]) / 2];

  // The grid: one thin, non-interactive rectangle per cell. Hover and click
  // are the map's own events (below), so they work with the grid hidden too.
  const grid = L.layerGroup(cells.map((cell) => L.rectangle(rectBounds(cell.rect), {
    className: 'lx-cell',
    weight: 1,
    fill: false,
    interactive: false,
  }))).addTo(map);

  // The hovered and the selected cell are drawn over the grid.
  const hoverBox = L.rectangle(bounds, {className: 'lx-cell-hover', weight: 2, fillOpacity: 0.08, interactive: false});
  const selectBox = L.rectangle(bounds, {className: 'lx-cell-selected', weight: 2, fillOpacity: 0.15, interactive: false});

  const hoverEl = document.getElementById('hover');
  let hovered = null;

  function setHovered(cell) {
    if (cell === hovered) return;
    hovered = cell;
    hoverEl.textContent = cell ? cell.label : '';
    hoverEl.classList.toggle('lx-shown', !!cell);
    if (cell) hoverBox.setBounds(rectBounds(cell.rect)).addTo(map);
    else hoverBox.remove();
  }

  map.on('mousemove', (e) => {
    const p = toPx(e.latlng);
    setHovered(cellAt(p.x, p.y));
  });
  map.on('mouseout', () => setHovered(null));

  // --- the panel ------------------------------------------------------------

  const panel = document.getElementById('panel');
  const field = (name, text) => { document.getElementById('panel-' + name).textContent = text; };
  let selected = null;

  function showPanel(cell) {
    selected = cell;
    if (!cell) {
      panel.hidden = true;
      selectBox.remove();
      return;
    }
    field('label', cell.label);
    field('name', cell.name || '(none)');
    field('region', cell.region || '(none)');
    field('grid', cell.grid[0] + ', ' + cell.grid[1]);
    field('references', String(cell.references));
    field('lights', String(cell.lights));
    field('land', cell.land ? 'yes' : 'no');
    const doors = cell.doors || [];
    field('doors', doors.length ? doors.map((d) => d.to).join(', ') : 'none');
    field('command', cell.command);
    panel.hidden = false;
    selectBox.setBounds(rectBounds(cell.rect)).addTo(map);
  }

  map.on('click', (e) => {
    const p = toPx(e.latlng);
    showPanel(cellAt(p.x, p.y));
  });
  document.getElementById('panel-close').addEventListener('click', () => showPanel(null));
  document.addEventListener('keydown', (e) => { if (e.key === 'Escape') showPanel(null); });
  // Clicks and scrolls inside the panel are the panel's, not the map's.
  L.DomEvent.disableClickPropagation(panel);
  L.DomEvent.disableScrollPropagation(panel);

  // --- doors to interiors ---------------------------------------------------

  // Circle markers rather than pin images: a full load order has thousands of
  // doors, and circles stay readable (and cheap) at every zoom.
  const doors = L.layerGroup();
  for (const cell of cells) {
    for (const door of cell.doors || []) {
      const popup = document.createElement('div');
      const to = document.createElement('strong');
      to.textContent = door.to;
      const id = document.createElement('div');
      id.className = 'lx-door-id';
      id.textContent = door.id + ' in ' + cell.label;
      popup.append('Door to ', to, id);
      L.circleMarker(toLatLng(door.px[0], door.px[1]), {
        className: 'lx-door',
        radius: 5,
        weight: 2,
        fillOpacity: 0.9,
        // A click on a door opens its popup and leaves the panel as it is.
        bubblingMouseEvents: false,
      }).bindPopup(popup).addTo(doors);
    }
  }
  doors.addTo(map);

  // Top left under the zoom buttons: the panel has the top right.
  L.control.layers(null, {'Cell grid': grid, 'Doors to interiors': doors}, {position: 'topleft'}).addTo(map);

  function escapeHtml(s) {
    return String(s).replace(/[&<>"']/g, (c) => '&#' + c.charCodeAt(0) + ';');
  }

  // For tests/web/check_map.mjs and for poking at the map from the console.
  window.lxmap = {
    map, data, tiles, grid, doors,
    cellAt, cellCenter, showPanel, toLatLng, toPx,
    // The viewport (client) position of a max-zoom pixel, for mouse events.
    clientPoint(px, py) {
      const p = map.latLngToContainerPoint(toLatLng(px, py));
      const box = map.getContainer().getBoundingClientRect();
      return {x: box.left + p.x, y: box.top + p.y};
    },
    get hovered() { return hovered; },
    get selected() { return selected; },
  };
})();
