// FoaReplay: reads the data that foa writes into replay.html — the
// container, its JSON header and its typed sections (docs/replay.md) — and
// answers what the page draws: per strategy, step and target the truth, the
// estimate, the particles, the pair, its status and the candidates kept.
// The same file runs in the page and under Node's test runner
// (tests/replay/), so the tests read the data exactly as the page does.
//
//   const replay = FoaReplay.decodeBase64(text);      // or decode(bytes)
//   replay.steps;                                     // recorded steps
//   replay.pairs(strategy, index);                    // [[target, a, b], ...]
//   replay.validTracks(strategy)[index];              // targets with a pair
//
// Warnings:
//  1. Steps are indexed 0 .. steps - 1 here; the run's step number is
//     firstStep + index (the demo's steps start at 1, the experiments' at 0).
//  2. A file of another format or schema version throws an Error naming it.
//  3. Positions come back within the quantisation step of docs/replay.md
//     (the box's side / 65534); absent ones are NaN.
'use strict';
(function (root) {
  const SCHEMA_VERSION = 1;
  const TYPES = {
    u8: Uint8Array, i8: Int8Array, u16: Uint16Array, u32: Uint32Array, f32: Float32Array,
  };
  // The status codes of docs/replay.md, by code.
  const STATUS = ['tracked', 'no-candidate', 'sensors-taken', 'not-chosen', 'not-measured',
                  'unassigned'];
  const ABSENT_POSITION = 65535;
  const POSITION_STEPS = 65534;
  const ABSENT_PARTICLE = -128;

  function bytesFromBase64(text) {
    const clean = text.replace(/\s+/g, '');
    if (typeof Buffer !== 'undefined' && typeof window === 'undefined') {
      return new Uint8Array(Buffer.from(clean, 'base64'));  // a copy: aligned at offset 0
    }
    const binary = atob(clean);
    const bytes = new Uint8Array(binary.length);
    for (let i = 0; i < binary.length; ++i) bytes[i] = binary.charCodeAt(i);
    return bytes;
  }

  class Replay {
    constructor(header, sections) {
      this.header = header;
      this.s = sections;
      this.steps = header.recorded_steps;
      this.firstStep = header.first_step;
      this.targets = header.targets;
      this.sensors = header.sensors;
      this.strategies = header.strategies;
      this.particlesPerTarget = sections.particles ? header.particles_per_target : 0;
      this.hasCandidates = Boolean(sections.candidate_count);
      const [lx, ly] = header.box.low;
      const [hx, hy] = header.box.high;
      this.low = [lx, ly];
      this.span = [hx - lx, hy - ly];
      this.noSensor = 2 ** (8 * sections.pair_a.BYTES_PER_ELEMENT) - 1;
      this.cache = {};
      if (this.hasCandidates) {
        // Where the candidates of (strategy, step, target) start, in the
        // flat candidate sections: a prefix sum of candidate_kept.
        const kept = sections.candidate_kept;
        const start = new Uint32Array(kept.length + 1);
        for (let i = 0; i < kept.length; ++i) start[i + 1] = start[i] + kept[i];
        if (start[kept.length] !== sections.candidate_a.length) {
          throw new Error('replay: candidate_kept sums to ' + start[kept.length] + ', but ' +
                          sections.candidate_a.length + ' candidates are stored');
        }
        this.candidateStart = start;
      }
    }

    stepNumber(index) { return this.firstStep + index; }
    // The index of step number `step`, clamped to the recorded steps.
    indexOf(step) { return Math.max(0, Math.min(this.steps - 1, Math.round(step - this.firstStep))); }

    // A quantised coordinate on `axis` (0: x, 1: y) back in metres; NaN when absent.
    coordinate(q, axis) {
      return q === ABSENT_POSITION ? NaN : this.low[axis] + (q / POSITION_STEPS) * this.span[axis];
    }
    point(section, i) {
      return [this.coordinate(section[2 * i], 0), this.coordinate(section[2 * i + 1], 1)];
    }
    // Slot of (strategy, step index, target) in the [strategy][step][target] sections.
    slot(strategy, index, target) { return (strategy * this.steps + index) * this.targets + target; }

    sensor(i) {
      const s = this.s;
      return {
        x: this.coordinate(s.sensor_x[i], 0), y: this.coordinate(s.sensor_y[i], 1),
        kind: s.sensor_kind[i] === 0 ? 'bearing' : 'range',
        heading: s.sensor_heading[i], fov: s.sensor_fov[i], range: s.sensor_range[i],
      };
    }
    // Every sensor's position, [x0, y0, x1, y1, ...] (cached).
    sensorPositions() {
      if (!this.cache.sensors) {
        const xy = new Float64Array(2 * this.sensors);
        for (let i = 0; i < this.sensors; ++i) {
          xy[2 * i] = this.coordinate(this.s.sensor_x[i], 0);
          xy[2 * i + 1] = this.coordinate(this.s.sensor_y[i], 1);
        }
        this.cache.sensors = xy;
      }
      return this.cache.sensors;
    }

    truth(index, target) { return this.point(this.s.truth, index * this.targets + target); }
    estimate(strategy, index, target) {
      return this.point(this.s.estimate, this.slot(strategy, index, target));
    }
    // [a, b], or null when the target has no pair.
    pair(strategy, index, target) {
      const i = this.slot(strategy, index, target);
      const a = this.s.pair_a[i];
      return a === this.noSensor ? null : [a, this.s.pair_b[i]];
    }
    pairError(strategy, index, target) {
      return this.s.pair_error[this.slot(strategy, index, target)];
    }
    status(strategy, index, target) {
      return STATUS[this.s.status[this.slot(strategy, index, target)]];
    }
    rmse(strategy, index) { return this.s.rmse[strategy * this.steps + index]; }

    // Every pair of the step, ordered by target: [[target, a, b], ...].
    pairs(strategy, index) {
      const list = [];
      for (let t = 0; t < this.targets; ++t) {
        const pair = this.pair(strategy, index, t);
        if (pair) list.push([t, pair[0], pair[1]]);
      }
      return list;
    }
    // Per step, the targets with a pair (the valid tracks) (cached).
    validTracks(strategy) { return this.perStep('valid' + strategy, strategy, (i) => this.s.pair_a[i] !== this.noSensor); }
    // Per step, the targets of status "tracked" (cached).
    trackedTargets(strategy) { return this.perStep('tracked' + strategy, strategy, (i) => this.s.status[i] === 0); }
    perStep(key, strategy, counts) {
      if (!this.cache[key]) {
        const per = new Int32Array(this.steps);
        for (let index = 0; index < this.steps; ++index) {
          const first = this.slot(strategy, index, 0);
          for (let t = 0; t < this.targets; ++t) per[index] += counts(first + t) ? 1 : 0;
        }
        this.cache[key] = per;
      }
      return this.cache[key];
    }

    // The particles kept of the target, [x0, y0, x1, y1, ...] in metres.
    particles(strategy, index, target) {
      if (!this.particlesPerTarget) return [];
      const slot = this.slot(strategy, index, target);
      const scale = this.s.particle_scale[slot];
      const [ex, ey] = this.estimate(strategy, index, target);
      const offsets = this.s.particles;
      const base = 2 * slot * this.particlesPerTarget;
      const out = [];
      for (let p = 0; p < this.particlesPerTarget; ++p) {
        const qx = offsets[base + 2 * p], qy = offsets[base + 2 * p + 1];
        if (qx === ABSENT_PARTICLE || qy === ABSENT_PARTICLE) continue;
        out.push(ex + qx * scale, ey + qy * scale);
      }
      return out;
    }
    // The half-width of the target's particle cloud in metres (0: none).
    particleSpread(strategy, index, target) {
      return this.particlesPerTarget ? 127 * this.s.particle_scale[this.slot(strategy, index, target)] : 0;
    }

    // {count, kept: [{a, b, error}, ...] lowest error first}, or null when
    // the replay records no candidates.
    candidates(strategy, index, target) {
      if (!this.hasCandidates) return null;
      const slot = this.slot(strategy, index, target);
      const kept = [];
      for (let c = this.candidateStart[slot]; c < this.candidateStart[slot + 1]; ++c) {
        kept.push({a: this.s.candidate_a[c], b: this.s.candidate_b[c], error: this.s.candidate_error[c]});
      }
      return {count: this.s.candidate_count[slot], kept};
    }
  }

  // The replay in `bytes` (a Uint8Array of the container).
  function decode(bytes) {
    if (bytes.byteOffset % 8 !== 0) bytes = new Uint8Array(bytes);  // typed views need alignment
    const magic = String.fromCharCode(bytes[0], bytes[1], bytes[2], bytes[3]);
    if (bytes.length < 8 || magic !== 'FOAR') throw new Error('replay: not a foa replay (no FOAR magic)');
    const headerLength = new DataView(bytes.buffer, bytes.byteOffset + 4, 4).getUint32(0, true);
    if (8 + headerLength > bytes.length) throw new Error('replay: the header runs past the data');
    const header = JSON.parse(new TextDecoder().decode(bytes.subarray(8, 8 + headerLength)));
    if (header.format !== 'foa-replay') throw new Error('replay: format ' + header.format + ', not foa-replay');
    if (header.schema_version !== SCHEMA_VERSION) {
      throw new Error('replay: schema version ' + header.schema_version + ', this page reads ' + SCHEMA_VERSION);
    }
    const dataStart = Math.ceil((8 + headerLength) / 8) * 8;
    const sections = {};
    for (const section of header.sections) {
      const Type = TYPES[section.type];
      if (!Type) throw new Error('replay: section ' + section.name + ' has unknown type ' + section.type);
      const begin = dataStart + section.offset;
      if (begin % Type.BYTES_PER_ELEMENT !== 0 || begin + section.length * Type.BYTES_PER_ELEMENT > bytes.length) {
        throw new Error('replay: section ' + section.name + ' lies outside the data');
      }
      sections[section.name] = new Type(bytes.buffer, bytes.byteOffset + begin, section.length);
    }
    return new Replay(header, sections);
  }

  function decodeBase64(text) { return decode(bytesFromBase64(text)); }

  const api = {SCHEMA_VERSION, STATUS, decode, decodeBase64, Replay};
  if (typeof module === 'object' && module.exports) module.exports = api;
  else root.FoaReplay = api;
})(typeof globalThis !== 'undefined' ? globalThis : this);
