// Accessibility: an axe-core audit of the chapter page and the author's guide reports no violation.
import fs from 'node:fs';
import { eq, openPage } from './common.mjs';

export const tests = [];
const test = (name, fn) => tests.push({ name, fn });
const axeSource = fs.readFileSync('node_modules/axe-core/axe.min.js', 'utf8');

async function audit(page) {
  await page.addScriptTag({ content: axeSource });
  return page.evaluate(async () => {
    const r = await window.axe.run(document, { resultTypes: ['violations'] });
    return r.violations.map((v) => `${v.id} (${v.impact}): ${v.help} — ${v.nodes.slice(0, 3).map((n) => n.target.join(' ')).join('; ')}`);
  });
}

for (const pagePath of ['index.html', 'embed.html']) {
  test(`axe-core finds no violation on ${pagePath}`, async ({ browser, url }) => {
    if (pagePath === 'embed.html' && !fs.existsSync('dist/embed.html')) throw new Error('dist/embed.html is missing');
    const { page } = await openPage(browser, url + pagePath);
    eq(await audit(page), [], `axe violations on ${pagePath}`);
    await page.close();
  });
}
