// The field-views figure on both back ends: every shape's field against its twin, goldens for three
// paintings, and the shape and paint chosen with real form controls, labels taken from the registry.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { nextFrame, waitForWidget } from '../helpers/browser.ts';
import { behaviourTest, forEachBackend, goldenTests } from '../helpers/suite.ts';
import { compareImages } from '../helpers/images.ts';
import { renderWidget, setWidgetState } from '../helpers/widgets.ts';
import { compareChannel, twinImage, widgetSource, widgetState } from '../helpers/plane.ts';
import { FIELD_VIEWS, SHAPES, SHAPE_FIELDS, fieldViewsStillColor } from '../../lib/scenes/field-views.ts';
import { planePoint } from '../../lib/plane.ts';

const WIDGET = 'field-views';

forEachBackend('field views', 'levels/1-distance.html', (session) => {
    for (const shape of SHAPES) {
        test(`the ${shape}'s field matches the float64 twin at pixel centres`, async () => {
            await setWidgetState(session.page, WIDGET, { shape });
            const field = SHAPE_FIELDS[shape].field;
            const report = await compareChannel(session.page, WIDGET, 128, 64, 0, (c, res) => field(planePoint(c, res, FIELD_VIEWS.halfHeight)));
            assert.equal(report.compared, 128 * 64);
            assert.ok(report.worst < 2e-6, JSON.stringify(report));
        });
    }

    goldenTests(session, WIDGET, [['box-sign', { shape: 'box', paint: 'sign' }], ['triangle-stripes', { shape: 'triangle', paint: 'stripes' }], ['ellipse-grey', { shape: 'ellipse', paint: 'grey' }], ['segment-stripes', { shape: 'segment', paint: 'stripes' }]]);

    for (const paint of ['sign', 'stripes', 'grey'] as const) {
        test(`the ${paint} painting matches its float64 twin (the still shown without WebGL2)`, async () => {
            await setWidgetState(session.page, WIDGET, { shape: 'segment', paint });
            const gpu = await renderWidget(session.page, WIDGET, 200, 100);
            const twin = twinImage(200, 100, (c, res) => fieldViewsStillColor(c, res, 'segment', paint));
            const result = compareImages(gpu, twin, { channel: 3, outlierShare: 0.01 });
            assert.ok(result.ok, result.message);
        });
    }

    test('the grey ramp is mid grey on the shape and darker inside than outside', async () => {
        await setWidgetState(session.page, WIDGET, { shape: 'circle', paint: 'grey' });
        const image = await renderWidget(session.page, WIDGET, 200, 100);
        const grey = (x: number, y: number) => image.data[(y * 200 + x) * 4];
        assert.ok(grey(100, 50) < 100, `centre ${grey(100, 50)}`);
        assert.ok(grey(2, 50) > 170, `far left ${grey(2, 50)}`);
        // The circle's rim, radius 0.8 of half-height 1.2: 0.8 / 1.2 · 50 ≈ 33 pixels right of centre.
        assert.ok(Math.abs(grey(133, 50) - 128) < 6, `rim ${grey(133, 50)}`);
    });

    behaviourTest(session, 'the radio buttons pick the shape and the paint, the readout gives the registry label, the program its define', async () => {
        await session.page.reload();
        await waitForWidget(session.page, WIDGET);
        const figure = session.page.locator(`[data-widget="${WIDGET}"]`);
        const readout = figure.locator('output');
        assert.match(await readout.textContent() ?? '', /sdBox2\(p, vec2\(0\.9, 0\.55\)\) · exact, L = 1$/);
        await figure.getByLabel('ellipse').check();
        await nextFrame(session.page);
        assert.match(await readout.textContent() ?? '', /sdEllipse.* · bound, L = 1$/);
        await figure.getByLabel('contour stripes').check();
        assert.equal((await widgetState(session.page, WIDGET)).paint, 'stripes');
        await session.page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
        assert.match(await widgetSource(session.page, WIDGET), /^#define PAINT_STRIPES$/m);
        // Keyboard: arrows move within a radio group.
        await figure.getByLabel('ellipse').focus();
        await session.page.keyboard.press('ArrowLeft');
        assert.equal((await widgetState(session.page, WIDGET)).shape, 'triangle');
        assert.match(await readout.textContent() ?? '', /sdEquilateralTriangle.* · exact, L = 1$/);
    });
});
