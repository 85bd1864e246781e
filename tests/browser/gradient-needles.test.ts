// The gradient-needles figure on both back ends: the field and every needle's float32 estimate
// against the float64 twin, the readout equal to what the picture shows at every h (blue and orange
// needles counted from the pixels), float32 noise showing where the twin has none, goldens, the
// knobs by keyboard, the still drawn without WebGL2, and the permalink.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import type { Page } from 'playwright-core';
import { openPage, waitForWidget } from '../helpers/browser.ts';
import { forEachBackend, goldenTests } from '../helpers/suite.ts';
import { compareImages } from '../helpers/images.ts';
import { renderWidget, setWidgetState } from '../helpers/widgets.ts';
import { compareChannel, twinImage, widgetState } from '../helpers/plane.ts';
import { ESTIMATORS, type Estimator, NEEDLES, type NeedleSummary, cellCentre, estimateGradient, isTrueLength, needleField, needleStillColor, summarizeNeedles, visibleCells } from '../../lib/scenes/gradient-needles.ts';
import { planePoint } from '../../lib/plane.ts';
import type { Vec2 } from '../../lib/vec.ts';

const WIDGET = 'gradient-needles';
const PAGE = 'levels/4-light.html';

function lastSummary(page: Page): Promise<NeedleSummary | null> {
    return page.evaluate((widget) => {
        const figure = document.querySelector<HTMLElement>(`figure[data-widget="${widget}"]`)!;
        return (window.signedDistance.widgets.get(figure) as unknown as { lastSummary: NeedleSummary | null }).lastSummary;
    }, WIDGET);
}

const cellOf = (p: Vec2): Vec2 => [Math.floor(p[0] / NEEDLES.spacing), Math.floor(p[1] / NEEDLES.spacing)];

forEachBackend('gradient needles', PAGE, (session) => {
    for (const estimator of ESTIMATORS) {
        for (const [h, tolerance] of [[1e-2, 2e-4], [1e-3, 2e-3]] as const) {
            test(`${estimator}, h = ${h}: the field at pixel centres and each needle's estimate match the float64 twin`, async () => {
                await setWidgetState(session.page, WIDGET, { estimator, h });
                const [width, height] = [160, 80];
                const field = await compareChannel(session.page, WIDGET, width, height, 0, (c, res) => needleField(planePoint(c, res, NEEDLES.halfHeight)));
                assert.ok(field.worst < 5e-6, JSON.stringify(field));
                for (const channel of [1, 2]) {
                    const estimate = await compareChannel(session.page, WIDGET, width, height, channel,
                        (c, res) => estimateGradient(estimator, cellCentre(cellOf(planePoint(c, res, NEEDLES.halfHeight))), h)[channel - 1]);
                    assert.ok(estimate.compared === width * height && estimate.worst < tolerance, JSON.stringify(estimate));
                }
            });
        }
    }

    for (const estimator of ESTIMATORS) {
        test(`${estimator}: at every h the readout counts exactly the blue and orange needles the picture shows`, async () => {
            const [width, height] = [480, 240];
            const { first, columns, rows } = visibleCells([width, height]);
            for (const h of [1e-6, 1e-4, 1e-2, NEEDLES.hRange[1]]) {
                await setWidgetState(session.page, WIDGET, { estimator, h });
                const image = await renderWidget(session.page, WIDGET, width, height);
                const summary = (await lastSummary(session.page))!;
                let blue = 0, orange = 0;
                for (let j = 0; j < rows; j++) {
                    for (let i = 0; i < columns; i++) {
                        const centre = cellCentre([first[0] + i, first[1] + j]);
                        const x = Math.round(((centre[0] / NEEDLES.halfHeight) * height + width) / 2 - 0.5);
                        const y = height - 1 - Math.round(((centre[1] / NEEDLES.halfHeight) * height + height) / 2 - 0.5);
                        const [r, , b] = image.data.slice((y * width + x) * 4, (y * width + x) * 4 + 3);
                        if (b > r + 60) blue++;
                        else if (r > b + 60) orange++;
                    }
                }
                assert.equal(summary.needles, columns * rows);
                assert.deepEqual({ h, blue, orange }, { h, blue: summary.trueLength, orange: summary.needles - summary.trueLength });
                const text = await session.page.locator(`[data-widget="${WIDGET}"] output`).textContent() ?? '';
                assert.ok(text.includes(`${summary.trueLength} of ${summary.needles} needles`), text);
            }
        });
    }

    test('float32 shows at h = 1e-6: needles the float64 twin keeps at length 1 come out orange on the GPU', async () => {
        const resolution: Vec2 = [480, 240];
        await setWidgetState(session.page, WIDGET, { estimator: 'central', h: 1e-6 });
        await renderWidget(session.page, WIDGET, ...resolution);
        const gpu = (await lastSummary(session.page))!;
        const twin = summarizeNeedles((cell) => estimateGradient('central', cellCentre(cell), 1e-6), resolution);
        assert.ok(twin.needles - twin.trueLength <= 2, JSON.stringify(twin));
        assert.ok(gpu.needles - gpu.trueLength > 20 && gpu.meanError > 10 * twin.meanError, JSON.stringify({ gpu, twin }));
        await setWidgetState(session.page, WIDGET, { h: 1e-3 });
        await renderWidget(session.page, WIDGET, ...resolution);
        const sound = (await lastSummary(session.page))!;
        assert.ok(sound.meanError < 0.1 && sound.needles - sound.trueLength < 10, JSON.stringify(sound));
    });

    goldenTests(session, WIDGET, [
        ['default', { estimator: 'central', h: 1e-3 }],
        ['forward-1e-6', { estimator: 'forward', h: 1e-6 }],
        ['simplex-0.3', { estimator: 'simplex', h: 0.3 }],
    ]);

    test('the picture matches its float64 twin (the still shown without WebGL2) where float32 does not matter', async () => {
        const state = { estimator: 'simplex' as Estimator, h: 0.05 };
        await setWidgetState(session.page, WIDGET, state);
        const gpu = await renderWidget(session.page, WIDGET, 320, 160);
        const ringed = (await lastSummary(session.page))!.worstCell;
        const twin = twinImage(320, 160, (c, res) => needleStillColor(c, res, state.estimator, state.h, ringed));
        const result = compareImages(gpu, twin, { channel: 3, outlierShare: 0.005 });
        assert.ok(result.ok, result.message);
    });

    test('the estimator and h are form controls; the readout names the cost and follows every change', async () => {
        await session.page.reload();
        await waitForWidget(session.page, WIDGET);
        const figure = session.page.locator(`[data-widget="${WIDGET}"]`);
        const readout = figure.locator('output');
        assert.match(await readout.textContent() ?? '', /^4 evaluations per needle/);
        await figure.getByLabel('forward differences').check();
        await session.page.waitForFunction((w) => /^3 evaluations/.test(document.querySelector(`[data-widget="${w}"] output`)?.textContent ?? ''), WIDGET);
        await figure.getByLabel('tetrahedral (a triangle in 2D)').check();
        await session.page.waitForFunction((w) => /^3 evaluations/.test(document.querySelector(`[data-widget="${w}"] output`)?.textContent ?? ''), WIDGET);
        const slider = figure.getByLabel('the offset h between the samples');
        await slider.focus();
        await session.page.keyboard.press('Home');
        assert.equal((await widgetState(session.page, WIDGET)).h, NEEDLES.hRange[0]);
        assert.equal(await slider.getAttribute('aria-valuetext'), 'h = 1.0e-6');
        await session.page.keyboard.press('End');
        assert.ok(Math.abs((await widgetState(session.page, WIDGET)).h as number / NEEDLES.hRange[1] - 1) < 1e-5);
        assert.equal(await slider.getAttribute('aria-valuetext'), 'h = 5.0e-1');
        await session.page.waitForFunction((w) => / of \d+ needles/.test(document.querySelector(`[data-widget="${w}"] output`)?.textContent ?? ''), WIDGET);
        assert.equal(await readout.getAttribute('aria-label'), 'how far the estimated gradients are from the exact ones');
    });

    test('while h moves the scores come back after the frame, and once it rests the ring and readout are the canvas\'s own', async () => {
        await session.page.reload();
        await waitForWidget(session.page, WIDGET);
        const slider = session.page.locator(`[data-widget="${WIDGET}"]`).getByLabel('the offset h between the samples');
        await slider.focus();
        for (let i = 0; i < 6; i++) await session.page.keyboard.press('ArrowRight');
        // Settled: no read on its way, and the scores are those of the state and the canvas's own size.
        const settled = await session.page.waitForFunction((w) => {
            const figure = document.querySelector(`[data-widget="${w}"]`) as HTMLElement;
            const widget = window.signedDistance.widgets.get(figure) as unknown as { awaited: string | null; summary: { key: string }; state: { estimator: string; h: number } };
            const canvas = figure.querySelector('canvas')!;
            if (widget.awaited !== null || !widget.summary.key.startsWith(`${widget.state.estimator} ${widget.state.h} `)) return null;
            return { key: widget.summary.key, width: canvas.width, height: canvas.height, text: figure.querySelector('output')!.textContent ?? '' };
        }, WIDGET).then((handle) => handle.jsonValue() as Promise<{ key: string; width: number; height: number; text: string }>);
        const live = (await lastSummary(session.page))!;
        const { h } = await widgetState(session.page, WIDGET);
        const { first, columns, rows } = visibleCells([settled.width, settled.height]);
        assert.equal(settled.key, `central ${h} ${first} ${columns} ${rows}`);
        assert.ok(settled.text.includes(`${live.trueLength} of ${live.needles} needles`), settled.text);
        // A still waits for its scores: the same state drawn offscreen at the canvas's size scores the same.
        await renderWidget(session.page, WIDGET, settled.width, settled.height);
        assert.deepEqual(await lastSummary(session.page), live);
    });

    test('a permalink restores the estimator and h; nothing went to the console', async () => {
        const { page: linked, problems: linkedProblems } = await openPage(session.browser, `${session.site.url}${PAGE}#${WIDGET}?estimator=forward&h=0.00002`);
        await waitForWidget(linked, WIDGET);
        assert.deepEqual(await widgetState(linked, WIDGET), { estimator: 'forward', h: 0.00002 });
        assert.match(await linked.locator(`[data-widget="${WIDGET}"] .knob-label`).last().textContent() ?? '', /h = 2\.0e-5/);
        await linked.close();
        assert.deepEqual(linkedProblems.console, []);
        assert.deepEqual(session.problems.console, []);
    });
});

test('isTrueLength is the 5 % rule the shader paints by', () => {
    assert.equal(isTrueLength([1.049, 0]), true);
    assert.equal(isTrueLength([0, 0.951]), true);
    assert.equal(isTrueLength([1.051, 0]), false);
    assert.equal(isTrueLength([0.7, 0.1]), false);
});
