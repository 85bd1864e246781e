// The smooth-union figure on both back ends: crease and blend panels against the twin, goldens for
// three blend radii, and the k slider driven by keyboard and pointer.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { waitForWidgets } from '../helpers/browser.ts';
import { behaviourTest, forEachBackend, goldenTests } from '../helpers/suite.ts';
import { setWidgetState } from '../helpers/widgets.ts';
import { compareChannel, widgetState } from '../helpers/plane.ts';
import { blendField, creaseField, smoothPanelPoint } from '../../lib/scenes/smooth-union.ts';

const WIDGET = 'smooth-union';

forEachBackend('smooth union', 'levels/2-algebra.html', (session) => {
    for (const k of [0.3, 0.8, 0.01]) {
        test(`both panels match the float64 twin at pixel centres (k = ${k})`, async () => {
            await setWidgetState(session.page, WIDGET, { k });
            const field = await compareChannel(session.page, WIDGET, 160, 80, 0, (c, res) => {
                const { panel, p } = smoothPanelPoint(c, res);
                return panel === 0 ? creaseField(p) : blendField(p, k);
            });
            const panels = await compareChannel(session.page, WIDGET, 160, 80, 1, (c, res) => smoothPanelPoint(c, res).panel);
            assert.equal(panels.worst, 0, JSON.stringify(panels));
            assert.ok(field.worst < 2e-6, JSON.stringify(field));
        });
    }

    goldenTests(session, WIDGET, [['default', { k: 0.3 }], ['crease', { k: 0.01 }], ['wide', { k: 0.8 }]]);

    behaviourTest(session, 'the k slider sets the blend by keyboard and pointer, and the readout gives the k/4 it lowers', async () => {
        await session.page.reload();
        await waitForWidgets(session.page);
        const slider = session.page.locator(`[data-widget="${WIDGET}"] input[type="range"]`);
        const readout = session.page.locator(`[data-widget="${WIDGET}"] output`);
        assert.match(await readout.textContent() ?? '', /opSmoothUnion\(a, b, 0\.30\), bound, L = 1 .*k\/4 = 0\.075$/);
        await slider.focus();
        await session.page.keyboard.press('End');
        assert.equal((await widgetState(session.page, WIDGET)).k, 1);
        assert.match(await readout.textContent() ?? '', /k\/4 = 0\.250$/);
        const box = (await slider.boundingBox())!;
        await session.page.mouse.click(box.x + 2, box.y + box.height / 2);
        const k = Number((await widgetState(session.page, WIDGET)).k);
        assert.ok(k < 0.05, `k = ${k}`);
        assert.match(await readout.textContent() ?? '', new RegExp(`k/4 = ${(k / 4).toFixed(3)}$`));
    });
});
