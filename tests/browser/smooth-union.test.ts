// The smooth-union figure on both back ends: crease and blend panels against the twin, goldens for
// three blend radii, and the k slider driven by keyboard and pointer.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import type { Browser, Page } from 'playwright-core';
import { BACKENDS, type Backend, type Site, waitForWidgets, closeSite, openWidgetPage } from '../helpers/browser.ts';
import { TOLERANCE, checkGolden } from '../helpers/images.ts';
import { renderWidget, setWidgetState } from '../helpers/widgets.ts';
import { compareChannel, widgetState } from '../helpers/plane.ts';
import { blendField, creaseField, smoothPanelPoint } from '../../lib/scenes/smooth-union.ts';

const WIDGET = 'smooth-union';

for (const backend of Object.keys(BACKENDS) as Backend[]) {
    describe(`smooth union on ${backend}`, () => {
        let browser: Browser, site: Site, page: Page;
        before(async () => ({ browser, site, page } = await openWidgetPage(backend, 'levels/2-algebra.html')));
        after(() => closeSite({ browser, site }));

        for (const k of [0.3, 0.8, 0.01]) {
            test(`both panels match the float64 twin at pixel centres (k = ${k})`, async () => {
                await setWidgetState(page, WIDGET, { k });
                const field = await compareChannel(page, WIDGET, 160, 80, 0, (c, res) => {
                    const { panel, p } = smoothPanelPoint(c, res);
                    return panel === 0 ? creaseField(p) : blendField(p, k);
                });
                const panels = await compareChannel(page, WIDGET, 160, 80, 1, (c, res) => smoothPanelPoint(c, res).panel);
                assert.equal(panels.worst, 0, JSON.stringify(panels));
                assert.ok(field.worst < 2e-6, JSON.stringify(field));
            });
        }

        for (const [name, k] of [['default', 0.3], ['crease', 0.01], ['wide', 0.8]] as const) {
            test(`matches its golden image: ${name}`, async () => {
                await setWidgetState(page, WIDGET, { k });
                const image = await renderWidget(page, WIDGET, 320, 160);
                const result = checkGolden(`${WIDGET}-${name}`, image, TOLERANCE[backend], { canUpdate: backend === 'llvmpipe' });
                assert.ok(result.ok, result.message);
            });
        }

        test('the k slider sets the blend by keyboard and pointer, and the readout gives the k/4 it lowers', async () => {
            await page.reload();
            await waitForWidgets(page);
            const slider = page.locator(`[data-widget="${WIDGET}"] input[type="range"]`);
            const readout = page.locator(`[data-widget="${WIDGET}"] output`);
            assert.match(await readout.textContent() ?? '', /opSmoothUnion\(a, b, 0\.30\), bound, L = 1 .*k\/4 = 0\.075$/);
            await slider.focus();
            await page.keyboard.press('End');
            assert.equal((await widgetState(page, WIDGET)).k, 1);
            assert.match(await readout.textContent() ?? '', /k\/4 = 0\.250$/);
            const box = (await slider.boundingBox())!;
            await page.mouse.click(box.x + 2, box.y + box.height / 2);
            const k = Number((await widgetState(page, WIDGET)).k);
            assert.ok(k < 0.05, `k = ${k}`);
            assert.match(await readout.textContent() ?? '', new RegExp(`k/4 = ${(k / 4).toFixed(3)}$`));
        });
    });
}
