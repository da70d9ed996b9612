// A PNG reader for the browser tests' screenshots: 8-bit RGB or RGBA, not
// interlaced (what Chromium writes), decoded with Node's zlib into RGBA
// pixels, and the two comparisons the tests make.
'use strict';
const zlib = require('node:zlib');

// {width, height, pixels}: pixels a Uint8Array of width x height RGBA.
function decodePng(bytes) {
  const signature = '89504e470d0a1a0a';
  if (bytes.subarray(0, 8).toString('hex') !== signature) throw new Error('not a PNG');
  let width = 0, height = 0, channels = 0;
  const data = [];
  for (let at = 8; at < bytes.length;) {
    const length = bytes.readUInt32BE(at);
    const type = bytes.subarray(at + 4, at + 8).toString('latin1');
    const chunk = bytes.subarray(at + 8, at + 8 + length);
    if (type === 'IHDR') {
      width = chunk.readUInt32BE(0);
      height = chunk.readUInt32BE(4);
      const [depth, colour, , , interlace] = chunk.subarray(8, 13);
      if (depth !== 8 || (colour !== 2 && colour !== 6) || interlace !== 0) {
        throw new Error('PNG of depth ' + depth + ', colour type ' + colour + ', interlace ' + interlace);
      }
      channels = colour === 6 ? 4 : 3;
    } else if (type === 'IDAT') {
      data.push(chunk);
    }
    at += 12 + length;
  }
  const raw = zlib.inflateSync(Buffer.concat(data));
  const stride = width * channels;
  const rows = new Uint8Array(height * stride);
  // Undo each row's filter (PNG spec 9.2): none, sub, up, average, Paeth.
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    const source = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; ++x) {
      const a = x >= channels ? rows[y * stride + x - channels] : 0;
      const b = y > 0 ? rows[(y - 1) * stride + x] : 0;
      const c = x >= channels && y > 0 ? rows[(y - 1) * stride + x - channels] : 0;
      let predictor = 0;
      if (filter === 1) predictor = a;
      else if (filter === 2) predictor = b;
      else if (filter === 3) predictor = (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        predictor = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      rows[y * stride + x] = (source[x] + predictor) & 0xff;
    }
  }
  const pixels = new Uint8Array(width * height * 4);
  for (let i = 0; i < width * height; ++i) {
    for (let k = 0; k < 4; ++k) pixels[4 * i + k] = k < channels ? rows[i * channels + k] : 255;
  }
  return {width, height, pixels};
}

// How many distinct colours the region [x0, x1) x [y0, y1) holds.
function distinctColours(image, [x0, y0, x1, y1] = [0, 0, image.width, image.height]) {
  const seen = new Set();
  for (let y = y0; y < y1; ++y) {
    for (let x = x0; x < x1; ++x) {
      const i = 4 * (y * image.width + x);
      seen.add((image.pixels[i] << 16) | (image.pixels[i + 1] << 8) | image.pixels[i + 2]);
    }
  }
  return seen.size;
}

// How many pixels of the region [x0, x1) x [y0, y1) differ between two
// images of one size.
function differingPixels(first, second, [x0, y0, x1, y1] = [0, 0, first.width, first.height]) {
  if (first.width !== second.width || first.height !== second.height) throw new Error('sizes differ');
  let count = 0;
  for (let y = y0; y < y1; ++y) {
    for (let x = x0; x < x1; ++x) {
      const i = 4 * (y * first.width + x);
      if (first.pixels[i] !== second.pixels[i] || first.pixels[i + 1] !== second.pixels[i + 1] ||
          first.pixels[i + 2] !== second.pixels[i + 2]) {
        ++count;
      }
    }
  }
  return count;
}

module.exports = {decodePng, distinctColours, differingPixels};
