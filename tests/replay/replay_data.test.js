// The replay's data as the page decodes it (replay_data.js), on the replays
// of a short seeded demo and a short line experiment: every figure the
// page shows per step and strategy is the run's own, from steps.csv,
// errors.csv and summary.json. Run by CTest (tests/replay/CMakeLists.txt):
//   node --test tests/replay/replay_data.test.js
'use strict';
const {test} = require('node:test');
const assert = require('node:assert/strict');
const fs = require('node:fs');
const path = require('node:path');
const {FoaReplay, PAGE_DIR, loadRun, replayData} = require('./run_files.js');

const demo = loadRun(process.env.FOA_REPLAY_DEMO_DIR, 'steps.csv');
const line = loadRun(process.env.FOA_REPLAY_LINE_DIR, 'errors.csv');
const f32 = Math.fround;

test('the page carries this very decoder', () => {
  assert.ok(demo.html.includes(fs.readFileSync(path.join(PAGE_DIR, 'replay_data.js'), 'utf8')));
});

test('the header is the run of summary.json', () => {
  const {replay, summary} = demo;
  assert.equal(replay.header.format, 'foa-replay');
  assert.equal(replay.header.schema_version, FoaReplay.SCHEMA_VERSION);
  assert.equal(replay.header.kind, 'demo');
  assert.equal(replay.steps, summary.steps);
  assert.equal(replay.header.steps, summary.steps);
  assert.equal(replay.firstStep, 1);
  assert.deepEqual(replay.strategies, Object.keys(summary.strategies));
  assert.equal(replay.targets, summary.targets);
  assert.equal(replay.sensors, summary.cameras);
  assert.equal(replay.header.seed, summary.seed);
  assert.equal(replay.header.metric, summary.metric);
  assert.equal(replay.header.threshold, summary.threshold);
  assert.equal(replay.particlesPerTarget, Number(process.env.FOA_REPLAY_PARTICLES));
});

test('per step and strategy the pairs, statuses, candidates and errors are steps.csv\'s', () => {
  const {replay, rows} = demo;
  assert.equal(rows.length, replay.steps * replay.strategies.length);
  for (const row of rows) {
    const s = replay.strategies.indexOf(row.strategy);
    const index = replay.indexOf(Number(row.step));
    const where = row.strategy + ' step ' + row.step;
    assert.ok(s >= 0, where);
    assert.equal(replay.stepNumber(index), Number(row.step), where);
    assert.equal(replay.validTracks(s)[index], Number(row.valid_tracks), where);
    assert.equal(replay.pairs(s, index).length, Number(row.valid_tracks), where);
    // Every target that fused no measurement has a status that says why.
    assert.equal(replay.trackedTargets(s)[index], Number(row.tracked_targets), where);
    let candidates = 0, error = 0;
    for (let t = 0; t < replay.targets; ++t) {
      candidates += replay.candidates(s, index, t).count;
      if (replay.pair(s, index, t)) error += replay.pairError(s, index, t);
    }
    assert.equal(candidates, Number(row.candidates), where);
    assert.ok(Math.abs(error - Number(row.total_error)) <= 1e-6 * (1 + Number(row.total_error)), where);
    assert.equal(replay.rmse(s, index), f32(Number(row.rmse)), where);
  }
});

test('statuses, candidates, pairs and particles are well formed', () => {
  const {replay} = demo;
  const threshold = replay.header.threshold;
  const [lx, ly] = replay.header.box.low, [hx, hy] = replay.header.box.high;
  const kept = replay.header.candidates_per_target;
  const seen = new Set();
  for (let s = 0; s < replay.strategies.length; ++s) {
    for (let index = 0; index < replay.steps; ++index) {
      const owner = new Map();
      for (const [t, a, b] of replay.pairs(s, index)) {
        assert.ok(a < b && b < replay.sensors, 'pair ' + a + ', ' + b);
        assert.ok(!owner.has(a) && !owner.has(b), 'a sensor in two pairs');
        owner.set(a, t);
        owner.set(b, t);
      }
      for (let t = 0; t < replay.targets; ++t) {
        const status = replay.status(s, index, t);
        seen.add(status);
        const pair = replay.pair(s, index, t);
        const {count, kept: list} = replay.candidates(s, index, t);
        assert.equal(list.length, Math.min(count, kept));
        for (let k = 1; k < list.length; ++k) assert.ok(list[k - 1].error <= list[k].error, 'least error first');
        for (const c of list) assert.ok(c.error <= f32(threshold) && c.a < c.b);
        if (pair) {
          assert.ok(status === 'tracked' || status === 'not-measured', status);
          assert.ok(replay.pairError(s, index, t) <= f32(threshold));
        } else if (status === 'no-candidate') {
          assert.equal(count, 0);
        } else if (status === 'sensors-taken') {
          for (const c of list) assert.ok(owner.has(c.a) || owner.has(c.b), 'a free candidate');
        } else {
          assert.equal(status, 'not-chosen');
          assert.ok(count > 0);
          // Greedy (Table 3) takes candidates while any is free: never this.
          assert.notEqual(replay.strategies[s], 'greedy');
        }
        const [x, y] = replay.truth(index, t);
        assert.ok(x >= lx && x <= hx && y >= ly && y <= hy);
        const cloud = replay.particles(s, index, t);
        assert.ok(cloud.length > 0 && cloud.length <= 2 * replay.particlesPerTarget);
        const [ex, ey] = replay.estimate(s, index, t);
        const spread = replay.particleSpread(s, index, t);
        for (let p = 0; p < cloud.length; p += 2) {
          assert.ok(Math.abs(cloud[p] - ex) <= spread * 1.0001 + 1e-9 && Math.abs(cloud[p + 1] - ey) <= spread * 1.0001 + 1e-9);
        }
      }
    }
  }
  // The short demo shows tracked targets and both kinds of untracked ones.
  for (const status of ['tracked', 'sensors-taken', 'no-candidate']) assert.ok(seen.has(status), status);
});

test('the line experiment\'s replay holds its steps from 0 and their errors', () => {
  const {replay, rows, summary} = line;
  assert.equal(replay.header.kind, 'line');
  assert.equal(replay.firstStep, 0);
  assert.equal(replay.steps, summary.steps);
  assert.deepEqual(replay.strategies, Object.keys(summary.strategies));
  assert.equal(replay.particlesPerTarget, 0);
  assert.equal(replay.hasCandidates, false);
  for (const row of rows) {
    const s = replay.strategies.indexOf(row.strategy);
    const index = replay.indexOf(Number(row.step));
    assert.equal(replay.rmse(s, index), f32(Math.sqrt(Number(row.squared_error))));
    let fallbacks = 0;
    for (let t = 0; t < replay.targets; ++t) fallbacks += replay.status(s, index, t) === 'not-measured' ? 1 : 0;
    assert.equal(fallbacks, Number(row.fallbacks));
    assert.equal(replay.pairs(s, index).length, replay.targets);  // every target has its pair
  }
  // Ten cameras on y = 0.
  for (let i = 0; i < replay.sensors; ++i) assert.ok(Math.abs(replay.sensor(i).y) < 1e-2);
});

test('another format or schema version is refused by name', () => {
  const bytes = Buffer.from(replayData(demo.html), 'base64');
  const corrupt = Buffer.from(bytes);
  corrupt[0] = 'X'.charCodeAt(0);
  assert.throws(() => FoaReplay.decode(new Uint8Array(corrupt)), /not a foa replay/);
  const length = bytes.readUInt32LE(4);
  const header = JSON.parse(bytes.subarray(8, 8 + length).toString('utf8'));
  header.schema_version = 2;
  const text = Buffer.from(JSON.stringify(header).padEnd(length, ' '));
  assert.equal(text.length, length);  // "1" and "2" take as many bytes
  const newer = Buffer.concat([bytes.subarray(0, 8), text, bytes.subarray(8 + length)]);
  assert.throws(() => FoaReplay.decode(new Uint8Array(newer)), /schema version 2, this page reads 1/);
});
