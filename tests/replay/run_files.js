// The files of a run the replay tests read: replay.html, decoded with the
// page's own decoder (simulation/replay/page/replay_data.js), and the
// run's steps.csv (the demo) or errors.csv (the experiments) and
// summary.json, against which it is checked.
'use strict';
const fs = require('node:fs');
const path = require('node:path');

const PAGE_DIR = path.join(__dirname, '..', '..', 'simulation', 'replay', 'page');
const FoaReplay = require(path.join(PAGE_DIR, 'replay_data.js'));

// RFC 4180 rows: fields split at commas outside double quotes.
function parseCsv(text) {
  const rows = [];
  for (const line of text.split('\n')) {
    if (line === '') continue;
    const fields = [];
    let field = '', quoted = false;
    for (let i = 0; i < line.length; ++i) {
      const c = line[i];
      if (quoted && c === '"' && line[i + 1] === '"') { field += '"'; ++i; }
      else if (c === '"') quoted = !quoted;
      else if (c === ',' && !quoted) { fields.push(field); field = ''; }
      else field += c;
    }
    fields.push(field);
    rows.push(fields);
  }
  const [header, ...body] = rows;
  return body.map((fields) => Object.fromEntries(header.map((name, i) => [name, fields[i]])));
}

// The base64 text of the data element of a replay.html.
function replayData(html) {
  const open = '<script type="application/octet-stream" id="foa-replay-data">';
  const begin = html.indexOf(open);
  if (begin < 0) throw new Error('replay.html holds no data element');
  return html.slice(begin + open.length, html.indexOf('</script>', begin));
}

// {dir, html, replay, summary, rows}: the run written into `dir` by a
// `foa demo` or `foa experiment` of the CTest fixture (tests/replay/CMakeLists.txt).
function loadRun(dir, table) {
  if (!dir || !fs.existsSync(path.join(dir, 'replay.html'))) {
    throw new Error('no replay.html in ' + dir + ': the fixture test replay_fixture writes it');
  }
  const html = fs.readFileSync(path.join(dir, 'replay.html'), 'utf8');
  return {
    dir,
    html,
    replay: FoaReplay.decodeBase64(replayData(html)),
    summary: JSON.parse(fs.readFileSync(path.join(dir, 'summary.json'), 'utf8')),
    rows: parseCsv(fs.readFileSync(path.join(dir, table), 'utf8')),
  };
}

module.exports = {FoaReplay, PAGE_DIR, loadRun, parseCsv, replayData};
