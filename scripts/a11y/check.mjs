// Runs axe-core on one HTML page in headless Chromium and prints what it finds.
//   node check.mjs /abs/path/index.html      (CHROMIUM: the browser, default /usr/bin/chromium)
// Exit status: 0 no violation, 1 violations, 2 the page or the browser could not be used.
import { createRequire } from 'node:module';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const require = createRequire(import.meta.url);
const axePath = require.resolve('axe-core/axe.min.js');
const axeVersion = require('axe-core/package.json').version;
const TIMEOUT_MS = 180_000;

// WCAG 2.0, 2.1 and 2.2 A and AA, and axe's best practices (heading-order, region, landmark-*,
// ...); td-has-header is marked experimental in axe, so it is turned on by name.
const AXE_OPTIONS = {
  runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa', 'wcag22aa',
                                   'best-practice'] },
  rules: { 'td-has-header': { enabled: true } },
  resultTypes: ['violations'],
};

function fail(message) {
  console.error(`check-accessibility: ${message}`);
  process.exit(2);
}

function withTimeout(promise, what) {
  let timer;
  const timeout = new Promise((_, reject) => {
    timer = setTimeout(() => reject(new Error(`${what} took more than ${TIMEOUT_MS / 1000} s`)),
                       TIMEOUT_MS);
  });
  return Promise.race([promise, timeout]).finally(() => clearTimeout(timer));
}

// One line of HTML, at most `max` characters.
function shorten(html, max = 160) {
  const line = html.replace(/\s+/g, ' ').trim();
  return line.length > max ? `${line.slice(0, max - 1)}…` : line;
}

const file = process.argv[2];
if (!file) fail('usage: node check.mjs /path/to/index.html');
const started = Date.now();

let browser;
try {
  browser = await chromium.launch({ executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
                                    headless: true, timeout: TIMEOUT_MS });
} catch (e) {
  fail(`cannot start Chromium: ${e.message.split('\n')[0]}`);
}

let results;
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  page.setDefaultTimeout(TIMEOUT_MS);
  await page.goto(pathToFileURL(file).href, { waitUntil: 'load', timeout: TIMEOUT_MS });
  // A reader can open every <details>; axe skips hidden content, so open them all first.
  await page.evaluate(() => document.querySelectorAll('details').forEach((d) => { d.open = true; }));
  await page.addScriptTag({ path: axePath });
  // Only what is printed comes back from the page: the rule, its help and up to 5 elements.
  results = await withTimeout(page.evaluate(async (options) => {
    const r = await window.axe.run(document, options);
    return r.violations.map((v) => ({
      id: v.id, impact: v.impact, help: v.help, helpUrl: v.helpUrl, count: v.nodes.length,
      nodes: v.nodes.slice(0, 5).map((n) => ({
        target: n.target.map((t) => [].concat(t).join(' ')).join(' >> '),
        html: n.html,
        why: [...n.any, ...n.all, ...n.none].map((c) => c.message).filter(Boolean).join('; '),
      })),
    }));
  }, AXE_OPTIONS), 'axe on the page');
} catch (e) {
  await browser.close();
  fail(`${file}: ${e.message.split('\n')[0]}`);
}
await browser.close();

for (const v of results) {
  console.log(`${v.id} [${v.impact}] ${v.help}: ${v.count} element${v.count === 1 ? '' : 's'}`);
  console.log(`  ${v.helpUrl}`);
  for (const n of v.nodes) {
    console.log(`  - ${n.target}`);
    console.log(`    ${shorten(n.html)}`);
    if (n.why) console.log(`    ${shorten(n.why, 240)}`);
  }
  if (v.count > v.nodes.length) console.log(`  … and ${v.count - v.nodes.length} more`);
}
const nodes = results.reduce((sum, v) => sum + v.count, 0);
const seconds = ((Date.now() - started) / 1000).toFixed(1);
console.log(results.length === 0
  ? `accessibility: no violation on ${file} (axe-core ${axeVersion}, ${seconds} s)`
  : `accessibility: ${results.length} rule${results.length === 1 ? '' : 's'} violated on ` +
    `${nodes} element${nodes === 1 ? '' : 's'} of ${file} (axe-core ${axeVersion}, ${seconds} s)`);
process.exit(results.length === 0 ? 0 : 1);
