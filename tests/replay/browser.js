// A headless Chromium driven through the DevTools protocol over a pipe
// (--remote-debugging-pipe: NUL-terminated JSON messages on file
// descriptors 3 and 4), so the browser tests need Node and the system's
// Chromium only: no npm package, no browser download. It records every
// network request, console message and uncaught exception of the page.
//
//   const browser = await Browser.launch(chromiumPath);
//   const page = await browser.open('file:///.../replay.html#step=5', {width: 1280, height: 800});
//   await page.waitFor('document.body.dataset.ready === "1"');
//   const png = await page.screenshot();
//   await browser.close();
'use strict';
const {spawn} = require('node:child_process');
const fs = require('node:fs');
const os = require('node:os');
const path = require('node:path');

const INSTALL_HINT = 'install it with scripts/install-deps.sh (the Debian package chromium)';

// The Chromium to use: FOA_CHROMIUM, as CMake found it; an Error naming the
// install script when it is missing.
function chromiumPath() {
  const chromium = process.env.FOA_CHROMIUM;
  if (!chromium || chromium.endsWith('NOTFOUND')) {
    throw new Error('Chromium is missing for the replay page tests: ' + INSTALL_HINT);
  }
  try {
    fs.accessSync(chromium, fs.constants.X_OK);
  } catch (error) {
    throw new Error('Chromium ' + chromium + ' cannot be run (' + error.code + '): ' + INSTALL_HINT);
  }
  return chromium;
}

class Page {
  constructor(browser, sessionId) {
    this.browser = browser;
    this.sessionId = sessionId;
    this.requests = [];    // URLs the page asked for
    this.console = [];     // {type, text}
    this.exceptions = [];  // messages of uncaught exceptions
  }

  send(method, params = {}) { return this.browser.send(method, params, this.sessionId); }

  onEvent(message) {
    const params = message.params;
    if (message.method === 'Network.requestWillBeSent') this.requests.push(params.request.url);
    if (message.method === 'Runtime.consoleAPICalled') {
      this.console.push({type: params.type, text: params.args.map((a) => a.value ?? a.description).join(' ')});
    }
    if (message.method === 'Log.entryAdded') this.console.push({type: params.entry.level, text: params.entry.text});
    if (message.method === 'Runtime.exceptionThrown') {
      const details = params.exceptionDetails;
      this.exceptions.push((details.exception && details.exception.description) || details.text);
    }
  }

  // The value of `expression` in the page.
  async evaluate(expression) {
    const reply = await this.send('Runtime.evaluate', {expression, returnByValue: true, awaitPromise: true});
    if (reply.exceptionDetails) throw new Error('in the page: ' + reply.exceptionDetails.text + ' (' + expression + ')');
    return reply.result.value;
  }

  // Polls `condition` (an expression) until it is true; fails after `seconds`.
  async waitFor(condition, seconds = 20) {
    const deadline = Date.now() + 1000 * seconds;
    while (Date.now() < deadline) {
      if (await this.evaluate('Boolean(' + condition + ')')) return;
      await new Promise((resolve) => setTimeout(resolve, 50));
    }
    throw new Error('the page never met ' + condition + '; its errors: ' + JSON.stringify(this.exceptions));
  }

  // Sets the URL fragment and waits for the page to draw it (data-frame rises).
  async setHash(hash) {
    const frame = await this.evaluate('Number(document.body.dataset.frame)');
    await this.evaluate('location.hash = ' + JSON.stringify(hash) + ', 0');
    await this.waitFor('Number(document.body.dataset.frame) > ' + frame);
  }

  async dataset() { return this.evaluate('Object.assign({}, document.body.dataset)'); }

  async screenshot() {
    const reply = await this.send('Page.captureScreenshot', {format: 'png'});
    return Buffer.from(reply.data, 'base64');
  }
}

class Browser {
  static async launch(chromium, extraArguments = []) {
    const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'foa-chromium-'));
    const child = spawn(chromium, [
      '--headless', '--no-sandbox', '--disable-gpu', '--remote-debugging-pipe', '--no-first-run',
      '--no-default-browser-check', '--disable-extensions', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--hide-scrollbars', '--mute-audio',
      '--user-data-dir=' + profile, ...extraArguments, 'about:blank',
    ], {stdio: ['ignore', 'ignore', 'pipe', 'pipe', 'pipe'], detached: true});
    const browser = new Browser(child, profile);
    await browser.send('Target.setDiscoverTargets', {discover: false});
    return browser;
  }

  constructor(child, profile) {
    this.child = child;
    this.profile = profile;
    this.nextId = 1;
    this.pending = new Map();
    this.pages = new Map();
    this.stderr = '';
    let buffer = Buffer.alloc(0);
    child.stderr.on('data', (data) => { this.stderr = (this.stderr + data).slice(-4000); });
    child.stdio[4].on('data', (data) => {
      buffer = Buffer.concat([buffer, data]);
      for (let end = buffer.indexOf(0); end >= 0; end = buffer.indexOf(0)) {
        const message = JSON.parse(buffer.subarray(0, end).toString('utf8'));
        buffer = buffer.subarray(end + 1);
        this.dispatch(message);
      }
    });
    this.exited = new Promise((resolve) => child.on('exit', resolve));
    this.exited.then(() => {
      for (const {reject} of this.pending.values()) reject(new Error('Chromium exited: ' + this.stderr));
      this.pending.clear();
    });
  }

  dispatch(message) {
    if (message.id !== undefined) {
      const waiting = this.pending.get(message.id);
      if (!waiting) return;
      this.pending.delete(message.id);
      if (message.error) waiting.reject(new Error(message.error.message));
      else waiting.resolve(message.result);
      return;
    }
    const page = this.pages.get(message.sessionId);
    if (page) page.onEvent(message);
  }

  send(method, params = {}, sessionId = undefined) {
    const id = this.nextId++;
    const message = JSON.stringify({id, method, params, sessionId});
    return new Promise((resolve, reject) => {
      this.pending.set(id, {resolve, reject});
      this.child.stdio[3].write(message + '\0');
    });
  }

  // A new tab of `width` x `height` CSS pixels (device scale 1), its network,
  // console and exceptions recorded from the start, opened at `url`; resolves
  // once the page has loaded.
  async open(url, {width = 1280, height = 800} = {}) {
    const {targetId} = await this.send('Target.createTarget', {url: 'about:blank'});
    const {sessionId} = await this.send('Target.attachToTarget', {targetId, flatten: true});
    const page = new Page(this, sessionId);
    this.pages.set(sessionId, page);
    for (const domain of ['Page', 'Runtime', 'Network', 'Log']) await page.send(domain + '.enable');
    await page.send('Emulation.setDeviceMetricsOverride', {width, height, deviceScaleFactor: 1, mobile: false});
    const loaded = new Promise((resolve) => {
      const onEvent = page.onEvent.bind(page);
      page.onEvent = (message) => {
        onEvent(message);
        if (message.method === 'Page.loadEventFired') resolve();
      };
    });
    await page.send('Page.navigate', {url});
    await loaded;
    return page;
  }

  async close() {
    try {
      await Promise.race([this.send('Browser.close'), this.exited]);
    } catch (error) {
      // Chromium may exit before it answers.
    }
    if (this.child.exitCode === null) this.child.kill('SIGKILL');
    await this.exited;
    // Chromium's helper processes (its own process group: detached) may
    // outlive it and still write the profile: they go first.
    try {
      process.kill(-this.child.pid, 'SIGKILL');
    } catch (error) {
      // None left.
    }
    fs.rmSync(this.profile, {recursive: true, force: true, maxRetries: 10, retryDelay: 100});
  }
}

module.exports = {Browser, chromiumPath, INSTALL_HINT};
