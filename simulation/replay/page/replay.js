// The replay page (docs/replay.md, "The page"): the scene of one step in one
// or two panes that share a view, the time controls, the target panel and
// the plot of every step. Everything is drawn on 2D canvases:
//  * a layer per pane, drawn again only when the view changes, holds what
//    no step changes: the region, the occluders, the sensors (dots when many
//    are in sight, markers when few) and, when few are in sight or asked
//    for, every field of view;
//  * each step draws over it the particles, the pairs, the estimates and
//    the true positions, skipping what lies out of sight or is smaller than
//    a pixel, so 10,000 cameras and 2,000 targets stay fluid.
// The state comes from the URL fragment too (#step=5&zoom=2&mode=overlay,
// docs/replay.md), and the page writes what it shows into data- attributes
// of <body>, for tests and other tools.
(function () {
  'use strict';
  const body = document.body;
  const errors = [];
  function noteError(message) {
    errors.push(String(message));
    body.dataset.errors = String(errors.length);
    body.dataset.errorMessages = JSON.stringify(errors.slice(0, 5));
  }
  body.dataset.errors = '0';
  window.addEventListener('error', (event) => noteError(event.message));
  window.addEventListener('unhandledrejection', (event) => noteError(event.reason));

  let replay;
  try {
    replay = FoaReplay.decodeBase64(document.getElementById('foa-replay-data').textContent);
  } catch (error) {
    noteError(error.message);
    const message = document.createElement('p');
    message.className = 'failure';
    message.textContent = 'This replay cannot be read: ' + error.message;
    document.getElementById('panes').append(message);
    return;
  }

  // Level of detail, by the number of sensors in sight of a pane.
  const MARKER_SENSORS = 1500;     // at most this many: triangles and squares, else dots
  const LABEL_SENSORS = 60;        // at most this many: their indices too
  const ALL_WEDGES_SENSORS = 150;  // "auto": every field of view up to this many
  const TASKED_WEDGES_SENSORS = 500;  // "auto": the tasked sensors' fields of view up to this many
  const PARTICLE_BUDGET = 60000;   // particles drawn per pane and strategy at most
  const HIT_PIXELS = 9;            // how near the pointer picks a target

  const header = replay.header;
  const colours = header.colours;
  const palette = colours.palette;
  const strategies = replay.strategies;
  const numStrategies = strategies.length;
  const numTargets = replay.targets;
  const numSensors = replay.sensors;
  const sensorXY = replay.sensorPositions();
  const sensors = Array.from({length: numSensors}, (unused, i) => replay.sensor(i));
  const isDemo = header.kind === 'demo';
  const box = {low: header.scene_box.low, high: header.scene_box.high};  // B, what "fit" shows
  const $ = (id) => document.getElementById(id);

  const state = {
    index: 0, playing: false, speed: 5, mode: 'side', a: 0, b: numStrategies > 1 ? 1 : 0,
    wedges: 'auto', particles: replay.particlesPerTarget > 0, selected: -1, hovered: -1,
  };
  const view = {cx: 0, cy: 0, scale: 1};  // centre, m; CSS pixels per metre
  let viewSet = false;
  let panes = [];

  function colourOf(target) { return palette[target % palette.length]; }
  function escapeHtml(text) {
    return String(text).replace(/[&<>"']/g, (c) => ({'&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;'}[c]));
  }
  function figure(value) {
    if (value === null || value === undefined || Number.isNaN(value)) return '\u2013';
    if (!Number.isFinite(value)) return value > 0 ? '\u221e' : '\u2212\u221e';
    return Math.abs(value) >= 1e4 || (Math.abs(value) < 1e-3 && value !== 0) ? value.toExponential(2) : String(Number(value.toPrecision(3)));
  }
  function sensorName(i) { return (sensors[i].kind === 'range' ? 'range sensor ' : 'camera ') + i; }

  // --- Panes and the view --------------------------------------------------

  // The strategies of each pane: two panes side by side, or one with the
  // second strategy drawn over the first.
  function paneStrategies() {
    if (numStrategies === 1) return [[0]];
    if (state.mode === 'overlay') return state.a === state.b ? [[state.a]] : [[state.a, state.b]];
    return [[state.a], [state.b]];
  }

  function layoutPanes() {
    const wanted = paneStrategies();
    if (panes.length !== wanted.length) {
      const holder = $('panes');
      holder.textContent = '';
      panes = wanted.map(() => {
        const root = document.createElement('div');
        root.className = 'pane';
        const title = document.createElement('div');
        title.className = 'pane-title';
        const canvas = document.createElement('canvas');
        root.append(title, canvas);
        holder.append(root);
        const pane = {root, title, canvas, ctx: canvas.getContext('2d'), w: 1, h: 1};
        attachPointer(pane);
        return pane;
      });
    }
    wanted.forEach((list, i) => { panes[i].strategies = list; });
    const ratio = window.devicePixelRatio || 1;
    for (const pane of panes) {
      pane.w = Math.max(1, pane.root.clientWidth);
      pane.h = Math.max(1, pane.root.clientHeight);
      const width = Math.round(pane.w * ratio), height = Math.round(pane.h * ratio);
      if (pane.canvas.width !== width || pane.canvas.height !== height) {
        pane.canvas.width = width;
        pane.canvas.height = height;
      }
      pane.ratio = ratio;
    }
  }

  function scaleToShow(low, high) {
    const pane = panes[0];
    const w = Math.max(high[0] - low[0], 1e-9), h = Math.max(high[1] - low[1], 1e-9);
    return 0.97 * Math.min(pane.w / w, pane.h / h);
  }
  function show(low, high) {
    view.scale = scaleToShow(low, high);
    view.cx = (low[0] + high[0]) / 2;
    view.cy = (low[1] + high[1]) / 2;
  }
  function fitScale() { return scaleToShow(box.low, box.high); }
  function zoomAbout(factor, u, v, pane) {
    const [x, y] = toWorld(pane, u, v);
    view.scale = Math.min(Math.max(view.scale * factor, fitScale() / 50), fitScale() * 5e4);
    view.cx = x - (u - pane.w / 2) / view.scale;
    view.cy = y + (v - pane.h / 2) / view.scale;
  }
  function toScreenX(pane, x) { return pane.w / 2 + (x - view.cx) * view.scale; }
  function toScreenY(pane, y) { return pane.h / 2 - (y - view.cy) * view.scale; }
  function toWorld(pane, u, v) { return [view.cx + (u - pane.w / 2) / view.scale, view.cy - (v - pane.h / 2) / view.scale]; }
  // The world box a pane shows: [xmin, ymin, xmax, ymax].
  function visibleBox(pane) {
    const [x0, y1] = toWorld(pane, 0, 0), [x1, y0] = toWorld(pane, pane.w, pane.h);
    return [x0, y0, x1, y1];
  }

  // --- The layer: what no step changes -------------------------------------

  function wedgePath(ctx, pane, i, limit) {
    const s = sensors[i];
    const u = toScreenX(pane, s.x), v = toScreenY(pane, s.y);
    const radius = Math.min(Number.isFinite(s.range) ? s.range * view.scale : limit, limit);
    if (s.kind === 'range' || s.fov >= 2 * Math.PI) {
      if (!Number.isFinite(s.range)) return false;
      ctx.moveTo(u + radius, v);
      ctx.arc(u, v, radius, 0, 2 * Math.PI);
      return true;
    }
    // Screen angles run clockwise: a heading h is -h on the canvas.
    ctx.moveTo(u, v);
    ctx.arc(u, v, radius, -(s.heading + s.fov / 2), -(s.heading - s.fov / 2));
    ctx.closePath();
    return true;
  }

  function drawOccluders(ctx, pane) {
    ctx.fillStyle = colours.occluder;
    ctx.strokeStyle = colours.occluder;
    for (const occluder of header.occluders) {
      ctx.beginPath();
      if (occluder.polygon) {
        occluder.polygon.forEach(([x, y], k) => (k ? ctx.lineTo : ctx.moveTo).call(ctx, toScreenX(pane, x), toScreenY(pane, y)));
        ctx.closePath();
        ctx.fill();
      } else if (occluder.disc) {
        const [x, y] = occluder.disc.center;
        ctx.arc(toScreenX(pane, x), toScreenY(pane, y), Math.max(occluder.disc.radius * view.scale, 0.5), 0, 2 * Math.PI);
        ctx.fill();
      } else if (occluder.segment) {
        const [[x0, y0], [x1, y1]] = occluder.segment;
        ctx.lineWidth = 3;
        ctx.moveTo(toScreenX(pane, x0), toScreenY(pane, y0));
        ctx.lineTo(toScreenX(pane, x1), toScreenY(pane, y1));
        ctx.stroke();
      }
    }
  }

  function drawRegion(ctx, pane) {
    const region = header.region;
    ctx.save();
    ctx.setLineDash([4, 4]);
    ctx.strokeStyle = colours.grid;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    if (region.box) {
      const [x0, y0] = region.box.min, [x1, y1] = region.box.max;
      ctx.rect(toScreenX(pane, x0), toScreenY(pane, y1), (x1 - x0) * view.scale, (y1 - y0) * view.scale);
    } else {
      const [x, y] = region.disc.center;
      ctx.arc(toScreenX(pane, x), toScreenY(pane, y), region.disc.radius * view.scale, 0, 2 * Math.PI);
    }
    ctx.stroke();
    ctx.restore();
  }

  // Which sensors are in sight, and how they are drawn at this view.
  function sensorsInSight(pane) {
    const [x0, y0, x1, y1] = visibleBox(pane);
    const list = [];
    for (let i = 0; i < numSensors; ++i) {
      const x = sensorXY[2 * i], y = sensorXY[2 * i + 1];
      if (x >= x0 && x <= x1 && y >= y0 && y <= y1) list.push(i);
    }
    return list;
  }

  // Panes of one size share their layer (they share the view): the layers
  // of the last frame, by what they depend on.
  let layers = new Map();
  let layersUsed = new Map();
  function drawLayer(pane) {
    const key = [pane.w, pane.h, pane.ratio, view.cx, view.cy, view.scale, state.wedges].join();
    const cached = layersUsed.get(key) || layers.get(key);
    if (cached) {
      layersUsed.set(key, cached);
      Object.assign(pane, cached.about);
      return cached.canvas;
    }
    const layer = {canvas: document.createElement('canvas'), about: {}};
    layer.canvas.width = Math.round(pane.w * pane.ratio);
    layer.canvas.height = Math.round(pane.h * pane.ratio);
    layersUsed.set(key, layer);
    const ctx = layer.canvas.getContext('2d');
    ctx.setTransform(pane.ratio, 0, 0, pane.ratio, 0, 0);
    ctx.fillStyle = colours.background;
    ctx.fillRect(0, 0, pane.w, pane.h);
    drawRegion(ctx, pane);
    const inSight = sensorsInSight(pane);
    const about = layer.about;
    about.inSight = inSight.length;
    about.allWedges = state.wedges === 'all' || (state.wedges === 'auto' && inSight.length <= ALL_WEDGES_SENSORS);
    about.sensorStyle = inSight.length <= MARKER_SENSORS ? 'markers' : 'dots';
    Object.assign(pane, about);
    const limit = 2 * Math.hypot(pane.w, pane.h);
    if (pane.allWedges) {
      ctx.beginPath();
      for (const i of inSight) wedgePath(ctx, pane, i, limit);
      ctx.fillStyle = colours.sensor;
      ctx.globalAlpha = 0.06;
      ctx.fill();
      ctx.globalAlpha = 0.25;
      ctx.strokeStyle = colours.sensor;
      ctx.lineWidth = 0.7;
      ctx.stroke();
      ctx.globalAlpha = 1;
    }
    drawOccluders(ctx, pane);
    ctx.fillStyle = colours.sensor;
    ctx.beginPath();
    for (const i of inSight) {
      const s = sensors[i];
      const u = toScreenX(pane, s.x), v = toScreenY(pane, s.y);
      if (pane.sensorStyle === 'dots') {
        ctx.rect(u - 1, v - 1, 2, 2);
      } else if (s.kind === 'range') {
        ctx.rect(u - 3.5, v - 3.5, 7, 7);
      } else if (s.fov >= 2 * Math.PI) {
        ctx.moveTo(u + 3.5, v);
        ctx.arc(u, v, 3.5, 0, 2 * Math.PI);
      } else {
        // A triangle pointing along the heading.
        const c = Math.cos(s.heading), d = -Math.sin(s.heading);
        ctx.moveTo(u + 8 * c, v + 8 * d);
        ctx.lineTo(u - 4 * c - 4.5 * d, v - 4 * d + 4.5 * c);
        ctx.lineTo(u - 4 * c + 4.5 * d, v - 4 * d - 4.5 * c);
        ctx.closePath();
      }
    }
    ctx.fill();
    if (inSight.length <= LABEL_SENSORS) {
      ctx.fillStyle = colours.ink;
      ctx.font = '10px system-ui, sans-serif';
      for (const i of inSight) ctx.fillText(String(i), toScreenX(pane, sensors[i].x) + 6, toScreenY(pane, sensors[i].y) - 5);
    }
    return layer.canvas;
  }

  // A 1-2-5 length of about 90 pixels, bottom left, on a white ground.
  function drawScaleBar(ctx, pane) {
    const metres = 90 / view.scale;
    const power = 10 ** Math.floor(Math.log10(metres));
    const length = [5, 2, 1].map((m) => m * power).find((m) => m <= metres) || power;
    const pixels = length * view.scale;
    const x = 12, y = pane.h - 14;
    ctx.font = '11px system-ui, sans-serif';
    const label = figure(length) + ' m';
    ctx.fillStyle = 'rgba(255, 255, 255, 0.85)';
    ctx.fillRect(x - 6, y - 10, pixels + ctx.measureText(label).width + 20, 20);
    ctx.fillStyle = colours.ink;
    ctx.fillRect(x, y, pixels, 2);
    ctx.fillRect(x, y - 4, 1, 6);
    ctx.fillRect(x + pixels - 1, y - 4, 1, 6);
    ctx.fillText(label, x + pixels + 6, y + 4);
  }

  // --- One step ------------------------------------------------------------

  function inView(pane, x, y, margin) {
    const u = toScreenX(pane, x), v = toScreenY(pane, y);
    return u >= -margin && u <= pane.w + margin && v >= -margin && v <= pane.h + margin;
  }

  function drawParticles(ctx, pane, strategy, counts) {
    const index = state.index;
    const visible = [];
    let total = 0;
    for (let t = 0; t < numTargets; ++t) {
      const spread = replay.particleSpread(strategy, index, t) * view.scale;
      if (spread < 1.5) continue;  // a cloud smaller than its dots
      const [x, y] = replay.estimate(strategy, index, t);
      if (!inView(pane, x, y, spread)) continue;
      visible.push(t);
      total += replay.particlesPerTarget;
    }
    const stride = Math.max(1, Math.ceil(total / PARTICLE_BUDGET));
    ctx.globalAlpha = 0.45;
    byColour(visible, (t) => t).forEach((bucket, colour) => {
      if (!bucket.length) return;
      ctx.beginPath();
      for (const t of bucket) {
        const cloud = replay.particles(strategy, index, t);
        for (let p = 0; p < cloud.length; p += 2 * stride) {
          ctx.rect(toScreenX(pane, cloud[p]) - 0.8, toScreenY(pane, cloud[p + 1]) - 0.8, 1.6, 1.6);
          ++counts.particles;
        }
      }
      ctx.fillStyle = palette[colour];
      ctx.fill();
    });
    ctx.globalAlpha = 1;
  }

  function drawTaskedWedges(ctx, pane, pairs, counts) {
    const limit = 2 * Math.hypot(pane.w, pane.h);
    ctx.lineWidth = 1;
    ctx.globalAlpha = 0.55;
    byColour(pairs, (pair) => pair[0]).forEach((bucket, colour) => {
      ctx.beginPath();
      for (const [, a, b] of bucket) {
        for (const i of [a, b]) {
          const reach = Number.isFinite(sensors[i].range) ? Math.min(sensors[i].range * view.scale, limit) : limit;
          if (inView(pane, sensors[i].x, sensors[i].y, reach) && wedgePath(ctx, pane, i, limit)) ++counts.wedges;
        }
      }
      ctx.strokeStyle = palette[colour];
      ctx.stroke();
    });
    ctx.globalAlpha = 1;
  }

  // Items by their target's palette colour: each colour is then one path,
  // one stroke or fill, however many items (thousands of separate strokes
  // are what would make a city slow).
  function byColour(items, targetOf) {
    const buckets = palette.map(() => []);
    for (const item of items) buckets[targetOf(item) % palette.length].push(item);
    return buckets;
  }

  function drawPairs(ctx, pane, pairs, overlaid) {
    ctx.lineWidth = overlaid ? 1.4 : 1.6;
    ctx.setLineDash(overlaid ? [6, 4] : []);
    byColour(pairs, (pair) => pair[0]).forEach((bucket, colour) => {
      if (!bucket.length) return;
      ctx.beginPath();
      for (const [t, a, b] of bucket) {
        const [x, y] = replay.truth(state.index, t);
        const u = toScreenX(pane, x), v = toScreenY(pane, y);
        for (const i of [a, b]) {
          ctx.moveTo(toScreenX(pane, sensors[i].x), toScreenY(pane, sensors[i].y));
          ctx.lineTo(u, v);
        }
      }
      ctx.strokeStyle = palette[colour];
      ctx.stroke();
    });
    ctx.setLineDash([]);
  }

  function drawCandidates(ctx, pane, strategy, target) {
    const candidates = replay.candidates(strategy, state.index, target);
    if (!candidates) return;
    const [x, y] = replay.estimate(strategy, state.index, target);
    const u = toScreenX(pane, x), v = toScreenY(pane, y);
    ctx.save();
    ctx.setLineDash([2, 3]);
    ctx.lineWidth = 1;
    ctx.strokeStyle = colours.ink;
    ctx.globalAlpha = 0.5;
    ctx.beginPath();
    for (const {a, b} of candidates.kept) {
      for (const i of [a, b]) {
        ctx.moveTo(toScreenX(pane, sensors[i].x), toScreenY(pane, sensors[i].y));
        ctx.lineTo(u, v);
      }
    }
    ctx.stroke();
    ctx.restore();
  }

  function drawTargets(ctx, pane) {
    const index = state.index;
    const [primary, overlay] = pane.strategies;
    const radius = numTargets > 300 && view.scale * 4 < 6 ? 2.2 : 4;
    const shown = [];
    for (let t = 0; t < numTargets; ++t) {
      const [x, y] = replay.truth(index, t);
      if (inView(pane, x, y, 12)) shown.push(t);
    }
    const at = (point) => [toScreenX(pane, point[0]), toScreenY(pane, point[1])];
    const ring = (u, v, r) => { ctx.moveTo(u + r, v); ctx.arc(u, v, r, 0, 2 * Math.PI); };
    byColour(shown, (t) => t).forEach((bucket, colour) => {
      if (!bucket.length) return;
      // The estimates: a cross (the pane's strategy), a ring (the overlaid one).
      ctx.beginPath();
      for (const t of bucket) {
        const [u, v] = at(replay.estimate(primary, index, t));
        ctx.moveTo(u - radius, v - radius); ctx.lineTo(u + radius, v + radius);
        ctx.moveTo(u - radius, v + radius); ctx.lineTo(u + radius, v - radius);
        if (overlay !== undefined) ring(...at(replay.estimate(overlay, index, t)), radius);
      }
      ctx.strokeStyle = palette[colour];
      ctx.lineWidth = 1.6;
      ctx.stroke();
      // The truth: a dot, ringed in white.
      ctx.beginPath();
      for (const t of bucket) ring(...at(replay.truth(index, t)), radius);
      ctx.fillStyle = palette[colour];
      ctx.fill();
      ctx.lineWidth = 1.2;
      ctx.strokeStyle = '#ffffff';
      ctx.stroke();
    });
    // Untracked by the pane's strategy: a red dashed ring.
    ctx.beginPath();
    for (const t of shown) {
      if (replay.status(primary, index, t) !== 'tracked') ring(...at(replay.truth(index, t)), radius + 4);
    }
    ctx.setLineDash([3, 2]);
    ctx.lineWidth = 1.2;
    ctx.strokeStyle = '#c62828';
    ctx.stroke();
    ctx.setLineDash([]);
    const chosen = state.selected >= 0 ? state.selected : state.hovered;
    if (chosen >= 0) {
      ctx.beginPath();
      ring(...at(replay.truth(index, chosen)), radius + 8);
      ctx.lineWidth = 2;
      ctx.strokeStyle = colours.ink;
      ctx.stroke();
    }
  }

  function drawPane(pane) {
    const ctx = pane.ctx;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(drawLayer(pane), 0, 0);
    ctx.setTransform(pane.ratio, 0, 0, pane.ratio, 0, 0);
    const counts = {particles: 0, wedges: 0};
    pane.drawnPairs = {};
    const tasked = state.wedges === 'tasked' ||
        (state.wedges === 'auto' && !pane.allWedges && pane.inSight <= TASKED_WEDGES_SENSORS);
    pane.strategies.forEach((strategy, k) => {
      const pairs = replay.pairs(strategy, state.index);
      if (tasked) drawTaskedWedges(ctx, pane, pairs, counts);
      if (state.particles) drawParticles(ctx, pane, strategy, counts);
      drawPairs(ctx, pane, pairs, k > 0);
      pane.drawnPairs[strategies[strategy]] = pairs;
    });
    const chosen = state.selected >= 0 ? state.selected : state.hovered;
    if (chosen >= 0) pane.strategies.forEach((strategy) => drawCandidates(ctx, pane, strategy, chosen));
    drawTargets(ctx, pane);
    drawScaleBar(ctx, pane);
    pane.counts = counts;
    pane.title.textContent = pane.strategies.map((s, k) => (k ? ' over ' : '') + strategies[s] + ': ' +
        replay.validTracks(s)[state.index] + ' valid tracks' + (k ? ' (dashed)' : '')).join('');
  }

  // --- The plot of every step ----------------------------------------------

  const plot = {canvas: $('plot'), layer: document.createElement('canvas'), key: '', left: 48, right: 130, top: 12, bottom: 24};
  const plotSeries = strategies.map((unused, s) => {
    if (isDemo) return Float64Array.from(replay.validTracks(s));
    return Float64Array.from({length: replay.steps}, (unused2, i) => replay.rmse(s, i) ** 2);
  });
  const plotLabel = isDemo ? 'valid tracks per step' : 'per-step squared error, m\u00b2';
  const plotMax = (() => {
    if (isDemo) return Math.max(1, numTargets, ...plotSeries.map((series) => series.reduce((m, v) => Math.max(m, v), 0)));
    // The experiments' errors have long tails: the axis stops at the 99th percentile.
    const pooled = plotSeries.flatMap((series) => Array.from(series)).filter(Number.isFinite).sort((x, y) => x - y);
    return pooled.length ? Math.max(pooled[Math.min(pooled.length - 1, Math.floor(0.99 * pooled.length))] * 1.05, 1e-12) : 1;
  })();

  // Multiples of a 1-2-5 step from 0 to about `top`, at most `count` + 1.
  function niceTicks(top, count) {
    const rough = top / count;
    const power = 10 ** Math.floor(Math.log10(rough));
    const step = [1, 2, 5, 10].map((m) => m * power).find((m) => m >= rough);
    const ticks = [];
    for (let value = 0; value <= top * 1.0001; value += step) ticks.push(Number(value.toPrecision(12)));
    return ticks;
  }

  function plotX(index) {
    const width = plot.w - plot.left - plot.right;
    return plot.left + (replay.steps > 1 ? (index / (replay.steps - 1)) * width : width / 2);
  }
  function plotIndex(u) {
    const width = plot.w - plot.left - plot.right;
    return Math.max(0, Math.min(replay.steps - 1, Math.round(((u - plot.left) / Math.max(width, 1)) * (replay.steps - 1))));
  }

  function drawPlotLayer() {
    const ratio = window.devicePixelRatio || 1;
    plot.w = Math.max(1, plot.canvas.clientWidth);
    plot.h = Math.max(1, plot.canvas.clientHeight);
    const key = [plot.w, plot.h, ratio].join();
    if (plot.key === key) return;
    plot.key = key;
    plot.ratio = ratio;
    for (const c of [plot.canvas, plot.layer]) {
      c.width = Math.round(plot.w * ratio);
      c.height = Math.round(plot.h * ratio);
    }
    const ctx = plot.layer.getContext('2d');
    ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    ctx.fillStyle = colours.background;
    ctx.fillRect(0, 0, plot.w, plot.h);
    const bottom = plot.h - plot.bottom, top = plot.top;
    const y = (value) => bottom - (Math.min(value, plotMax) / plotMax) * (bottom - top);
    ctx.font = '11px system-ui, sans-serif';
    ctx.fillStyle = colours.ink;
    ctx.strokeStyle = colours.grid;
    ctx.lineWidth = 1;
    for (const value of niceTicks(plotMax, 4)) {
      ctx.beginPath();
      ctx.moveTo(plot.left, y(value) + 0.5);
      ctx.lineTo(plot.w - plot.right, y(value) + 0.5);
      ctx.stroke();
      ctx.fillText(figure(value), 4, y(value) + 4);
    }
    ctx.fillText(plotLabel + ', step ' + replay.stepNumber(0) + ' to ' + replay.stepNumber(replay.steps - 1) +
        (replay.steps > 2 * (plot.w - plot.left - plot.right) ? ' (line: the mean of a pixel\u2019s steps; shade: their range)' : ''),
        plot.left, plot.h - 6);
    // Each strategy: every step when they fit; else, per pixel column, the
    // range of its steps faintly and their mean as the line.
    const width = Math.max(1, Math.round(plot.w - plot.left - plot.right));
    const columns = replay.steps > 2 * width;
    plotSeries.forEach((series, s) => {
      ctx.strokeStyle = palette[s % palette.length];
      ctx.lineWidth = 1.3;
      if (!columns) {
        ctx.beginPath();
        series.forEach((value, i) => (i ? ctx.lineTo : ctx.moveTo).call(ctx, plotX(i), y(value)));
        ctx.stroke();
      } else {
        const means = [];
        ctx.globalAlpha = 0.18;
        ctx.beginPath();
        for (let column = 0; column < width; ++column) {
          const from = Math.floor((column / width) * replay.steps), to = Math.max(from + 1, Math.floor(((column + 1) / width) * replay.steps));
          let low = Infinity, high = -Infinity, sum = 0;
          for (let i = from; i < to; ++i) { low = Math.min(low, series[i]); high = Math.max(high, series[i]); sum += series[i]; }
          const u = plot.left + column + 0.5;
          ctx.moveTo(u, y(low));
          ctx.lineTo(u, y(high));
          means.push([u, y(sum / (to - from))]);
        }
        ctx.stroke();
        ctx.globalAlpha = 1;
        ctx.beginPath();
        means.forEach(([u, v], i) => (i ? ctx.lineTo : ctx.moveTo).call(ctx, u, v));
        ctx.stroke();
      }
      ctx.fillStyle = palette[s % palette.length];
      ctx.fillRect(plot.w - plot.right + 12, top + 14 * s + 2, 14, 3);
      ctx.fillStyle = colours.ink;
      ctx.fillText(strategies[s], plot.w - plot.right + 32, top + 14 * s + 8);
    });
  }

  function drawPlot() {
    drawPlotLayer();
    const ctx = plot.canvas.getContext('2d');
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(plot.layer, 0, 0);
    ctx.setTransform(plot.ratio, 0, 0, plot.ratio, 0, 0);
    const u = Math.round(plotX(state.index)) + 0.5;
    ctx.strokeStyle = colours.ink;
    ctx.lineWidth = 1;
    ctx.beginPath();
    ctx.moveTo(u, plot.top - 4);
    ctx.lineTo(u, plot.h - plot.bottom + 2);
    ctx.stroke();
  }

  // --- The panel -------------------------------------------------------------

  const STATUS_TEXT = {
    'no-candidate': 'untracked: no candidate \u2014 no pair of sensors that both see its estimate has an error within \u03b4\u2080',
    'sensors-taken': 'untracked: its sensors are taken \u2014 each of its candidate pairs shares a sensor with another target\u2019s pair',
    'not-chosen': 'untracked: a candidate pair with both sensors free was not chosen',
    'unassigned': 'no pair',
  };

  function targetPanel(target) {
    const index = state.index;
    const [tx, ty] = replay.truth(index, target);
    let html = '<h2><span class="swatch" style="background:' + colourOf(target) + '"></span>target ' + target + '</h2>';
    html += '<p>true position (' + figure(tx) + ', ' + figure(ty) + ') m</p>';
    for (let s = 0; s < numStrategies; ++s) {
      const status = replay.status(s, index, target);
      const pair = replay.pair(s, index, target);
      const [ex, ey] = replay.estimate(s, index, target);
      html += '<h2>' + escapeHtml(strategies[s]) + '</h2>';
      let text;
      if (status === 'tracked') {
        text = 'tracked by ' + sensorName(pair[0]) + ' and ' + pair[1] + ' (error ' + figure(replay.pairError(s, index, target)) + ')';
      } else if (status === 'not-measured') {
        text = 'assigned ' + sensorName(pair[0]) + ' and ' + pair[1] + ', ' + (isDemo
          ? 'but neither truly sees it, so nothing was measured'
          : 'but their measurement could not be used (a fallback)');
      } else {
        text = STATUS_TEXT[status];
      }
      html += '<p class="' + (status === 'tracked' ? 'status-tracked' : 'status-untracked') + '">' + escapeHtml(text) + '</p>';
      html += '<p>estimate (' + figure(ex) + ', ' + figure(ey) + ') m, ' + figure(Math.hypot(ex - tx, ey - ty)) + ' m from the truth</p>';
      const candidates = replay.candidates(s, index, target);
      if (!candidates) continue;
      if (candidates.count === 0) continue;
      const owner = new Map();
      for (const [t, a, b] of replay.pairs(s, index)) { owner.set(a, t); owner.set(b, t); }
      html += '<p class="note">' + candidates.count + ' candidate pair' + (candidates.count === 1 ? '' : 's') +
          (candidates.kept.length < candidates.count ? ', the ' + candidates.kept.length + ' of least error:' : ':') + '</p>';
      html += '<table><tr><th>sensors</th><th>error</th><th></th></tr>';
      for (const {a, b, error} of candidates.kept) {
        const isChosen = pair && pair[0] === a && pair[1] === b;
        const taken = [a, b].filter((i) => owner.has(i) && owner.get(i) !== target).map((i) => i + ' by target ' + owner.get(i));
        html += '<tr' + (isChosen ? ' class="chosen"' : '') + '><td>' + a + '\u2013' + b + '</td><td>' + figure(error) + '</td><td>' +
            (isChosen ? 'chosen' : taken.length ? 'taken: ' + taken.join(', ') : 'free') + '</td></tr>';
      }
      html += '</table>';
    }
    return html;
  }

  function stepPanel() {
    const index = state.index;
    let html = '<h2>step ' + replay.stepNumber(index) + '</h2><table><tr><th>strategy</th><th>valid tracks</th><th>tracked</th><th>RMSE, m</th></tr>';
    for (let s = 0; s < numStrategies; ++s) {
      html += '<tr><td><span class="swatch" style="background:' + palette[s % palette.length] + '"></span>' + escapeHtml(strategies[s]) +
          '</td><td>' + replay.validTracks(s)[index] + '</td><td>' + replay.trackedTargets(s)[index] + ' of ' + numTargets +
          '</td><td>' + figure(replay.rmse(s, index)) + '</td></tr>';
    }
    html += '</table>';
    html += '<p class="note">Point at a target for ' + (replay.hasCandidates ? 'its candidate pairs and why it is untracked' : 'its pair and its estimate') +
        '; click to keep it.</p>';
    html += '<h2>key</h2><p class="note">dot: true position; cross: estimate' + (numStrategies > 1 ? ' (ring: the overlaid strategy\u2019s)' : '') +
        '; lines: the pair of sensors tasked to it; red dashed ring: untracked' +
        (replay.particlesPerTarget ? '; specks: up to ' + replay.particlesPerTarget + ' particles of its filter' : '') +
        (sensors.some((x) => x.kind === 'bearing') ? '; triangles: cameras along their headings' : '') +
        (sensors.some((x) => x.kind === 'range') ? '; squares: range sensors' : '') +
        (header.occluders.length ? '; grey: occluders' : '') + '.</p>';
    html += '<p class="note">Keys: \u2190 \u2192 a step (shift: 10), space play, + \u2212 zoom, 0 fit, Esc clears the target. ' +
        'Drag to pan, wheel to zoom.</p>';
    html += '<p class="note">' + numSensors + ' sensors, ' + numTargets + ' targets, ' +
        (header.recorded_steps < header.steps ? 'the first ' + header.recorded_steps + ' of ' : '') + header.steps + ' steps; metric ' +
        escapeHtml(header.metric) + (header.metric ? ', \u03b4\u2080 = ' + (header.threshold === null ? '\u221e' : figure(header.threshold)) : '') +
        ', seed ' + header.seed + '.</p>';
    return html;
  }

  // --- Drawing everything and saying what was drawn --------------------------

  let frameWanted = false;
  let frames = 0;  // drawn so far (data-frame)
  function requestRender() {
    if (frameWanted) return;
    frameWanted = true;
    requestAnimationFrame(render);
  }

  function render() {
    const start = performance.now();
    frameWanted = false;
    layers = layersUsed;
    layersUsed = new Map();
    layoutPanes();
    if (!viewSet) {
      show(header.view.low, header.view.high);
      viewSet = true;
      if (pendingHash) applyHash(pendingHash);
      pendingHash = null;
    }
    panes.forEach(drawPane);
    drawPlot();
    const target = state.selected >= 0 ? state.selected : state.hovered;
    $('info').innerHTML = target >= 0 ? targetPanel(target) + stepPanel() : stepPanel();
    $('slider').value = String(state.index);
    $('step-label').textContent = 'step ' + replay.stepNumber(state.index) + ' of ' + replay.stepNumber(0) + '\u2013' + replay.stepNumber(replay.steps - 1);
    $('play').textContent = state.playing ? 'pause' : 'play';
    reflect();
    body.dataset.renderMs = (performance.now() - start).toFixed(1);
  }

  function reflect() {
    const data = body.dataset;
    const byName = (f) => Object.fromEntries(strategies.map((name, s) => [name, f(s)]));
    data.kind = header.kind;
    data.steps = String(replay.steps);
    data.runSteps = String(header.steps);
    data.firstStep = String(replay.firstStep);
    data.strategies = JSON.stringify(strategies);
    data.step = String(replay.stepNumber(state.index));
    data.mode = state.mode;
    data.shown = JSON.stringify(panes.map((pane) => pane.strategies.map((s) => strategies[s])));
    data.validTracks = JSON.stringify(byName((s) => replay.validTracks(s)[state.index]));
    data.trackedTargets = JSON.stringify(byName((s) => replay.trackedTargets(s)[state.index]));
    data.pairs = JSON.stringify(Object.assign({}, ...panes.map((pane) => pane.drawnPairs)));
    data.view = JSON.stringify(visibleBox(panes[0]).map((v) => Number(v.toPrecision(6))));
    data.zoom = String(Number((view.scale / fitScale()).toPrecision(4)));
    data.selected = String(state.selected);
    data.sensorStyle = panes[0].sensorStyle;
    data.sensorsInSight = String(panes[0].inSight);
    data.wedges = String(panes.reduce((n, pane) => n + pane.counts.wedges, 0) + (panes[0].allWedges ? panes[0].inSight : 0));
    data.particlesDrawn = String(panes.reduce((n, pane) => n + pane.counts.particles, 0));
    data.frame = String(++frames);
    data.ready = '1';
  }

  // --- State from and to the URL fragment ------------------------------------

  let pendingHash = null;
  function strategyIndex(text) {
    const byName = strategies.indexOf(text);
    if (byName >= 0) return byName;
    const number = Number(text);
    return Number.isInteger(number) && number >= 0 && number < numStrategies ? number : -1;
  }
  function applyHash(hash) {
    const params = new URLSearchParams(hash.replace(/^#/, ''));
    const number = (name) => (params.has(name) && Number.isFinite(Number(params.get(name))) ? Number(params.get(name)) : null);
    if (number('step') !== null) state.index = replay.indexOf(number('step'));
    if (params.get('mode') === 'side' || params.get('mode') === 'overlay') state.mode = params.get('mode');
    for (const key of ['a', 'b']) {
      const s = params.has(key) ? strategyIndex(params.get(key)) : -1;
      if (s >= 0) state[key] = s;
    }
    if (['auto', 'all', 'tasked', 'off'].includes(params.get('wedges'))) state.wedges = params.get('wedges');
    if (params.has('particles')) state.particles = params.get('particles') !== '0' && replay.particlesPerTarget > 0;
    if (number('target') !== null) state.selected = number('target') >= 0 && number('target') < numTargets ? Math.round(number('target')) : -1;
    if (number('speed') !== null && number('speed') > 0) state.speed = number('speed');
    layoutPanes();
    if (params.get('view') === 'fit') show(box.low, box.high);
    if (number('zoom') !== null && number('zoom') > 0) view.scale = fitScale() * number('zoom');
    if (number('x') !== null) view.cx = number('x');
    if (number('y') !== null) view.cy = number('y');
    setPlaying(params.get('play') === '1');
    syncControls();
    requestRender();
  }
  let hashTimer = 0;
  function writeHash() {
    clearTimeout(hashTimer);
    hashTimer = setTimeout(() => {
      const params = new URLSearchParams({
        step: replay.stepNumber(state.index), mode: state.mode, a: strategies[state.a], b: strategies[state.b],
        zoom: (view.scale / fitScale()).toPrecision(4), x: view.cx.toPrecision(7), y: view.cy.toPrecision(7), wedges: state.wedges,
      });
      if (state.selected >= 0) params.set('target', state.selected);
      history.replaceState(null, '', '#' + params.toString());
    }, 300);
  }
  window.addEventListener('hashchange', () => applyHash(location.hash));

  // --- Input -----------------------------------------------------------------

  function setIndex(index) {
    state.index = Math.max(0, Math.min(replay.steps - 1, index));
    writeHash();
    requestRender();
  }
  let lastTick = 0, carried = 0;
  function tick(now) {
    if (!state.playing) return;
    carried += (Math.min(now - lastTick, 250) / 1000) * state.speed;
    lastTick = now;
    const steps = Math.floor(carried);
    if (steps > 0) {
      carried -= steps;
      setIndex(state.index + steps);
      if (state.index >= replay.steps - 1) setPlaying(false);
    }
    if (state.playing) requestAnimationFrame(tick);
  }
  function setPlaying(playing) {
    if (playing && state.index >= replay.steps - 1) state.index = 0;
    const starting = playing && !state.playing;
    state.playing = playing;
    if (starting) {
      lastTick = performance.now();
      carried = 0;
      requestAnimationFrame(tick);
    }
    requestRender();
  }

  function syncControls() {
    $('strategy-a').value = String(state.a);
    $('strategy-b').value = String(state.b);
    $('mode').value = state.mode;
    $('wedges').value = state.wedges;
    $('particles').checked = state.particles;
    const speed = $('speed');
    if (![...speed.options].some((option) => Number(option.value) === state.speed)) {
      speed.append(new Option(state.speed + '/s', String(state.speed)));
    }
    speed.value = String(state.speed);
  }

  function pickTarget(pane, u, v) {
    let best = -1, bestDistance = HIT_PIXELS;
    for (let t = 0; t < numTargets; ++t) {
      for (const [x, y] of [replay.truth(state.index, t), replay.estimate(pane.strategies[0], state.index, t)]) {
        const d = Math.hypot(toScreenX(pane, x) - u, toScreenY(pane, y) - v);
        if (d < bestDistance) { bestDistance = d; best = t; }
      }
    }
    return best;
  }

  function attachPointer(pane) {
    const canvas = pane.canvas;
    let drag = null;
    const at = (event) => {
      const rect = canvas.getBoundingClientRect();
      return [event.clientX - rect.left, event.clientY - rect.top];
    };
    canvas.addEventListener('pointerdown', (event) => {
      const [u, v] = at(event);
      drag = {u, v, cx: view.cx, cy: view.cy, moved: false};
      canvas.setPointerCapture(event.pointerId);
    });
    canvas.addEventListener('pointermove', (event) => {
      const [u, v] = at(event);
      if (drag) {
        if (Math.hypot(u - drag.u, v - drag.v) > 3) drag.moved = true;
        if (drag.moved) {
          canvas.classList.add('dragging');
          view.cx = drag.cx - (u - drag.u) / view.scale;
          view.cy = drag.cy + (v - drag.v) / view.scale;
          writeHash();
          requestRender();
        }
        return;
      }
      const hovered = pickTarget(pane, u, v);
      if (hovered !== state.hovered) {
        state.hovered = hovered;
        requestRender();
      }
    });
    canvas.addEventListener('pointerup', (event) => {
      canvas.classList.remove('dragging');
      if (drag && !drag.moved) {
        const [u, v] = at(event);
        state.selected = pickTarget(pane, u, v);
        writeHash();
        requestRender();
      }
      drag = null;
    });
    canvas.addEventListener('pointerleave', () => {
      if (state.hovered >= 0) {
        state.hovered = -1;
        requestRender();
      }
    });
    canvas.addEventListener('wheel', (event) => {
      event.preventDefault();
      const [u, v] = at(event);
      zoomAbout(Math.exp(-event.deltaY * (event.deltaMode === 1 ? 0.05 : 0.0015)), u, v, pane);
      writeHash();
      requestRender();
    }, {passive: false});
  }

  function zoomCentre(factor) {
    const pane = panes[0];
    zoomAbout(factor, pane.w / 2, pane.h / 2, pane);
    writeHash();
    requestRender();
  }

  function setUp() {
    document.title = header.title || 'foa replay';
    $('title').textContent = header.title || 'foa replay';
    const slider = $('slider');
    slider.max = String(replay.steps - 1);
    slider.addEventListener('input', () => setIndex(Number(slider.value)));
    $('previous').addEventListener('click', () => setIndex(state.index - 1));
    $('next').addEventListener('click', () => setIndex(state.index + 1));
    $('play').addEventListener('click', () => setPlaying(!state.playing));
    $('speed').addEventListener('change', (event) => { state.speed = Number(event.target.value); });
    for (const key of ['a', 'b']) {
      const select = $('strategy-' + key);
      strategies.forEach((name, s) => select.append(new Option(name, String(s))));
      select.addEventListener('change', () => { state[key] = Number(select.value); writeHash(); requestRender(); });
    }
    if (numStrategies < 2) {
      for (const id of ['strategy-b-label', 'mode-label']) $(id).hidden = true;
    }
    $('mode').addEventListener('change', (event) => { state.mode = event.target.value; writeHash(); requestRender(); });
    $('wedges').addEventListener('change', (event) => { state.wedges = event.target.value; writeHash(); requestRender(); });
    $('particles').disabled = replay.particlesPerTarget === 0;
    $('particles').addEventListener('change', (event) => { state.particles = event.target.checked; requestRender(); });
    $('fit').addEventListener('click', () => { show(box.low, box.high); writeHash(); requestRender(); });
    $('zoom-in').addEventListener('click', () => zoomCentre(1.5));
    $('zoom-out').addEventListener('click', () => zoomCentre(1 / 1.5));
    const scrub = (event) => { const rect = plot.canvas.getBoundingClientRect(); setIndex(plotIndex(event.clientX - rect.left)); };
    plot.canvas.addEventListener('pointerdown', (event) => { plot.canvas.setPointerCapture(event.pointerId); scrub(event); });
    plot.canvas.addEventListener('pointermove', (event) => { if (event.buttons & 1) scrub(event); });
    document.addEventListener('keydown', (event) => {
      const tag = event.target.tagName;
      if (tag === 'SELECT' && (event.key === 'ArrowUp' || event.key === 'ArrowDown')) return;
      const jump = event.shiftKey ? 10 : 1;
      const actions = {
        ArrowRight: () => setIndex(state.index + jump), ArrowLeft: () => setIndex(state.index - jump),
        Home: () => setIndex(0), End: () => setIndex(replay.steps - 1),
        ' ': () => setPlaying(!state.playing), '+': () => zoomCentre(1.5), '=': () => zoomCentre(1.5),
        '-': () => zoomCentre(1 / 1.5), '0': () => { show(box.low, box.high); writeHash(); requestRender(); },
        Escape: () => { state.selected = -1; writeHash(); requestRender(); },
      };
      if (event.key === ' ' && tag === 'BUTTON') return;  // the button's own click
      const action = actions[event.key];
      if (action) {
        event.preventDefault();
        action();
      }
    });
    new ResizeObserver(() => { plot.key = ''; requestRender(); })
        .observe(document.querySelector('main'));
    syncControls();
    pendingHash = location.hash;
    requestRender();
  }

  setUp();
})();
