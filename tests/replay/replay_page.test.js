// The replay page in a real browser: headless Chromium opens the
// replay.html of a short seeded demo (and of a scene of 4,000 cameras) and
// the test reads what the page reports of itself in data- attributes of
// <body> (docs/replay.md, "The page"), its screenshots, its console and
// its network requests, through the DevTools protocol (browser.js). Run by
// CTest (tests/replay/CMakeLists.txt):
//   FOA_CHROMIUM=/usr/bin/chromium node --test tests/replay/replay_page.test.js
'use strict';
const {test, before, after} = require('node:test');
const assert = require('node:assert/strict');
const path = require('node:path');
const {pathToFileURL} = require('node:url');
const {Browser, chromiumPath} = require('./browser.js');
const {decodePng, distinctColours, differingPixels} = require('./png.js');
const {loadRun} = require('./run_files.js');

const demo = loadRun(process.env.FOA_REPLAY_DEMO_DIR, 'steps.csv');
const many = loadRun(process.env.FOA_REPLAY_MANY_DIR, 'steps.csv');
const STEP = 7;  // the step the tests look at

let browser;
before(async () => { browser = await Browser.launch(chromiumPath()); });
after(async () => { if (browser) await browser.close(); });

function urlOf(run, hash) { return pathToFileURL(path.join(run.dir, 'replay.html')).href + hash; }

async function openAt(run, hash) {
  const page = await browser.open(urlOf(run, hash));
  await page.waitFor('document.body.dataset.ready === "1"');
  return page;
}

// The page asked for nothing but its own file, and logged no error.
function assertQuiet(page, run) {
  assert.deepEqual(page.requests, [urlOf(run, '').split('#')[0]], 'network requests');
  assert.deepEqual(page.exceptions, [], 'uncaught exceptions');
  assert.deepEqual(page.console.filter((m) => m.type === 'error' || m.type === 'warning'), [], 'console');
}

test('the page shows the run of steps.csv at the step of its URL', async () => {
  const page = await openAt(demo, '#step=' + STEP);
  const data = await page.dataset();
  const {replay, rows} = demo;
  assert.equal(Number(data.steps), replay.steps);
  assert.equal(Number(data.steps), new Set(rows.map((row) => row.step)).size);
  assert.deepEqual(JSON.parse(data.strategies), [...new Set(rows.map((row) => row.strategy))]);
  assert.equal(Number(data.step), STEP);
  const valid = JSON.parse(data.validTracks);
  const tracked = JSON.parse(data.trackedTargets);
  for (const row of rows.filter((r) => Number(r.step) === STEP)) {
    assert.equal(valid[row.strategy], Number(row.valid_tracks), row.strategy);
    assert.equal(tracked[row.strategy], Number(row.tracked_targets), row.strategy);
  }
  // Side by side: the first two strategies, each pane drawing its step's pairs.
  assert.deepEqual(JSON.parse(data.shown), [[replay.strategies[0]], [replay.strategies[1]]]);
  const pairs = JSON.parse(data.pairs);
  for (let s = 0; s < 2; ++s) {
    assert.deepEqual(pairs[replay.strategies[s]], replay.pairs(s, replay.indexOf(STEP)));
    assert.equal(pairs[replay.strategies[s]].length, valid[replay.strategies[s]]);
  }
  assert.equal(data.errors, '0');
  assertQuiet(page, demo);
});

// The first scene pane's box in screenshot pixels, [x0, y0, x1, y1).
async function sceneBox(page) {
  return JSON.parse(await page.evaluate(
      'JSON.stringify((r => [r.left, r.top, r.right, r.bottom].map(Math.round))(' +
      'document.querySelector("#panes canvas").getBoundingClientRect()))'));
}

test('moving to another step draws that step\'s pairs, and the picture changes', async () => {
  const page = await openAt(demo, '#step=' + STEP);
  const first = decodePng(await page.screenshot());
  const scene = await sceneBox(page);
  assert.ok(scene[2] - scene[0] > 200 && scene[3] - scene[1] > 200, 'scene pane ' + scene);
  // The scene itself is not blank: its background, sensors, occluders and
  // the targets' colours.
  assert.ok(distinctColours(first, scene) > 20, 'colours in the scene: ' + distinctColours(first, scene));
  const {replay} = demo;
  const last = replay.stepNumber(replay.steps - 1);
  // Another step, nothing else changed: the scene pane is drawn anew.
  await page.setHash('#step=' + last);
  assert.equal(Number((await page.dataset()).step), last);
  const moved = decodePng(await page.screenshot());
  assert.deepEqual(await sceneBox(page), scene);
  assert.ok(differingPixels(first, moved, scene) > 200,
            'scene pixels changed: ' + differingPixels(first, moved, scene));
  await page.setHash('#step=' + last + '&mode=overlay&a=' + replay.strategies[2] + '&b=' + replay.strategies[0]);
  const data = await page.dataset();
  assert.equal(Number(data.step), last);
  assert.deepEqual(JSON.parse(data.shown), [[replay.strategies[2], replay.strategies[0]]]);
  const pairs = JSON.parse(data.pairs);
  for (const s of [2, 0]) assert.deepEqual(pairs[replay.strategies[s]], replay.pairs(s, replay.steps - 1));
  const second = decodePng(await page.screenshot());
  assert.ok(differingPixels(first, second) > 1000, 'pixels changed: ' + differingPixels(first, second));
  // The arrow keys step too.
  await page.send('Input.dispatchKeyEvent', {type: 'keyDown', key: 'ArrowLeft', code: 'ArrowLeft', windowsVirtualKeyCode: 37});
  await page.send('Input.dispatchKeyEvent', {type: 'keyUp', key: 'ArrowLeft', code: 'ArrowLeft', windowsVirtualKeyCode: 37});
  await page.waitFor('document.body.dataset.step === "' + (last - 1) + '"');
  assertQuiet(page, demo);
});

test('zoom narrows the view about its centre and changes the picture', async () => {
  const page = await openAt(demo, '#step=' + STEP + '&view=fit');
  const before = JSON.parse((await page.dataset()).view);
  const wide = decodePng(await page.screenshot());
  await page.setHash('#step=' + STEP + '&view=fit&zoom=3');
  const data = await page.dataset();
  const after = JSON.parse(data.view);
  assert.equal(Number(data.zoom), 3);
  const width = (box) => box[2] - box[0];
  assert.ok(Math.abs(width(after) - width(before) / 3) < 1e-3 * width(before), before + ' then ' + after);
  assert.ok(Math.abs((after[0] + after[2]) - (before[0] + before[2])) < 1e-3 * width(before), 'same centre');
  const narrow = decodePng(await page.screenshot());
  assert.ok(differingPixels(wide, narrow) > 1000);
  assertQuiet(page, demo);
});

test('a chosen target shows its candidates and why it is untracked', async () => {
  const {replay} = demo;
  const index = replay.indexOf(STEP);
  // A target that greedy leaves untracked at some step, and one it tracks.
  let untracked = null;
  for (let i = 0; i < replay.steps && !untracked; ++i) {
    for (let t = 0; t < replay.targets && !untracked; ++t) {
      if (replay.status(0, i, t) === 'sensors-taken') untracked = {i, t};
    }
  }
  assert.ok(untracked, 'the short demo leaves a target untracked');
  const page = await openAt(demo, '#step=' + replay.stepNumber(untracked.i) + '&target=' + untracked.t);
  assert.equal((await page.dataset()).selected, String(untracked.t));
  const text = await page.evaluate('document.getElementById("info").innerText');
  assert.match(text, new RegExp('target ' + untracked.t));
  assert.match(text, /its sensors are taken/);
  const {count, kept} = replay.candidates(0, untracked.i, untracked.t);
  assert.match(text, new RegExp(count + ' candidate pair'));
  assert.match(text, new RegExp(kept[0].a + '\u2013' + kept[0].b));
  assert.match(text, /taken: \d+ by target \d+/);
  const tracked = replay.pairs(0, index)[0];
  await page.setHash('#step=' + STEP + '&target=' + tracked[0]);
  assert.match(await page.evaluate('document.getElementById("info").innerText'),
               new RegExp('tracked by camera ' + tracked[1] + ' and ' + tracked[2]));
  assertQuiet(page, demo);
});

test('clicking a target chooses it, clicking the plot jumps to a step, play runs to the end', async () => {
  const {replay} = demo;
  const index = replay.indexOf(STEP);
  const page = await openAt(demo, '#step=' + STEP + '&view=fit');
  const click = async (x, y) => {
    for (const type of ['mousePressed', 'mouseReleased']) {
      await page.send('Input.dispatchMouseEvent', {type, x, y, button: 'left', clickCount: 1});
    }
  };
  // Target 0's true position on the first pane, from the box it shows.
  const view = JSON.parse((await page.dataset()).view);
  const pane = await page.evaluate('(() => { const r = document.querySelector(".pane canvas").getBoundingClientRect(); return [r.left, r.top, r.width, r.height]; })()');
  const [x, y] = replay.truth(index, 0);
  await click(pane[0] + ((x - view[0]) / (view[2] - view[0])) * pane[2],
              pane[1] + ((view[3] - y) / (view[3] - view[1])) * pane[3]);
  await page.waitFor('document.body.dataset.selected === "0"');
  assert.match(await page.evaluate('document.getElementById("info").innerText'), /target 0/);
  // The plot's middle: the middle step (its axis runs from 48 px to 130 px
  // short of its right edge).
  const plot = await page.evaluate('(() => { const r = document.getElementById("plot").getBoundingClientRect(); return [r.left, r.top, r.width, r.height]; })()');
  await click(plot[0] + 48 + 0.5 * (plot[2] - 48 - 130), plot[1] + plot[3] / 2);
  const middle = replay.stepNumber(Math.round(0.5 * (replay.steps - 1)));
  await page.waitFor('document.body.dataset.step === "' + middle + '"');
  // Playing at 60 steps a second reaches the last step and stops there.
  await page.setHash('#step=' + replay.stepNumber(0) + '&play=1&speed=60');
  await page.waitFor('document.body.dataset.step === "' + replay.stepNumber(replay.steps - 1) + '"');
  await page.waitFor('document.getElementById("play").textContent === "play"');
  assertQuiet(page, demo);
});

test('4,000 cameras: dots and no fields of view at fit, markers and wedges close up', async () => {
  const page = await openAt(many, '#step=1&view=fit');
  let data = await page.dataset();
  assert.equal(Number(data.sensorsInSight), many.replay.sensors);
  assert.equal(data.sensorStyle, 'dots');
  assert.equal(data.wedges, '0');
  // Clouds smaller than their dots are skipped: at this scale most are.
  const allParticles = 2 * many.replay.targets * many.replay.particlesPerTarget;
  assert.ok(Number(data.particlesDrawn) < allParticles / 4, data.particlesDrawn + ' of ' + allParticles);
  // Close up: a few sensors in sight, drawn as markers with every field of view.
  await page.setHash('#step=1&view=fit&zoom=12');
  data = await page.dataset();
  assert.ok(Number(data.sensorsInSight) < 300, data.sensorsInSight);
  assert.equal(data.sensorStyle, 'markers');
  assert.equal(data.wedges, data.sensorsInSight);
  assert.ok(Number(data.particlesDrawn) > 0);
  assertQuiet(page, many);
});
