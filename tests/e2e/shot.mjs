// Screenshots for a person to look at: node tests/e2e/shot.mjs [page] [out.png] [width] [css selector]
import { launch, serve } from './browser.mjs';
import { WIDGET_SELECTOR } from '../../web/interface.js';
const [pagePath = 'index.html', out = 'target/shot.png', width = '1100', selector = ''] = process.argv.slice(2);
const srv = await serve('dist');
const browser = await launch();
const page = await browser.newPage({ viewport: { width: Number(width), height: 900 } });
page.on('console', (m) => console.log(`console.${m.type()}: ${m.text()}`));
page.on('pageerror', (e) => console.log(`pageerror: ${e.message}`));
await page.goto(srv.url + pagePath);
await page.waitForFunction((sel) => [...document.querySelectorAll(sel)].every((e) => e.readout), WIDGET_SELECTOR);
if (selector) await page.locator(selector).screenshot({ path: out });
else await page.screenshot({ path: out, fullPage: true });
await browser.close();
srv.close();
console.log(`saved ${out}`);
