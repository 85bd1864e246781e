// The field slicer on both back ends: its pixels against the float64 twin at pixel centres and
// against golden images, its emptiness past the poles, its knob driven by hand, and a broken
// shader shown as a mapped error in the figure.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import type { Browser, Page } from 'playwright-core';
import { BACKENDS, type Backend, type Site, waitForWidgets, closeSite, openWidgetPage } from '../helpers/browser.ts';
import { TOLERANCE, checkGolden } from '../helpers/images.ts';
import { renderRaw, renderWidget, setWidgetState } from '../helpers/widgets.ts';
import { SLICER, type SlicerPixel, slicerPixel, slicerViewMap } from '../../lib/scenes/field-slicer.ts';
import { type MarchResult, raymarch } from '../../lib/march.ts';
import { sdSphere } from '../../lib/sdf.ts';

const STATUS = { 1: 'hit', 2: 'miss', 3: 'out-of-steps' } as Record<number, string>;

/** Compares the GPU's raw march and field values with the twin; a one-pixel band at silhouettes is masked. */
async function compareWithTwin(page: Page, sliceZ: number, width: number, height: number) {
    await setWidgetState(page, 'field-slicer', { sliceZ });
    const raw = await renderRaw(page, 'field-slicer', width, height);
    const twin: { pixel: SlicerPixel; march: MarchResult | null }[] = [];
    for (let y = 0; y < height; y++) {
        for (let x = 0; x < width; x++) {
            const pixel = slicerPixel([x + 0.5, y + 0.5], [width, height], sliceZ);
            twin.push({ pixel, march: pixel.panel === 'view' ? raymarch(slicerViewMap(sliceZ), pixel.ro, pixel.rd, SLICER.march) : null });
        }
    }
    const statusAt = (x: number, y: number) => twin[y * width + x]?.march?.status;
    const report = { compared: 0, masked: 0, statusMismatches: 0, depthMismatches: 0, stepsOffByMoreThanOne: 0, fieldWorst: 0, panelsWrong: 0 };
    for (let y = 0; y < height; y++) {
        for (let x = 0; x < width; x++) {
            const i = y * width + x;
            const [r, g, b, a] = raw.data.slice(i * 4, i * 4 + 4);
            const expected = twin[i];
            if ((expected.pixel.panel === 'view') !== (a === 0)) {
                report.panelsWrong++;
                continue;
            }
            if (expected.pixel.panel === 'slice' || expected.march === null) {
                if (expected.pixel.panel === 'slice') report.fieldWorst = Math.max(report.fieldWorst, Math.abs(r - sdSphere(expected.pixel.p, SLICER.radius)));
                continue;
            }
            const march = expected.march;
            const neighbours = [[x - 1, y], [x + 1, y], [x, y - 1], [x, y + 1]].filter(([nx, ny]) => nx >= 0 && ny >= 0 && nx < width && ny < height);
            if (neighbours.some(([nx, ny]) => statusAt(nx, ny) !== march.status)) {
                report.masked++;
                continue;
            }
            report.compared++;
            if (STATUS[b] !== march.status) report.statusMismatches++;
            else if (march.status === 'hit') {
                if (Math.abs(r - march.t) > 2 * SLICER.march.epsilon * march.t + 1e-4) report.depthMismatches++;
                if (Math.abs(g - march.steps) > 1) report.stepsOffByMoreThanOne++;
            }
        }
    }
    return report;
}

for (const backend of Object.keys(BACKENDS) as Backend[]) {
    describe(`field slicer on ${backend}`, () => {
        let browser: Browser, site: Site, page: Page;
        before(async () => ({ browser, site, page } = await openWidgetPage(backend, 'levels/3-march.html')));
        after(() => closeSite({ browser, site }));

        for (const [sliceZ, width, height] of [[0.3, 192, 96], [-0.55, 192, 96], [0.45, 96, 120]]) {
            test(`matches the float64 twin at pixel centres (z = ${sliceZ}, ${width}×${height})`, async () => {
                const report = await compareWithTwin(page, sliceZ, width, height);
                assert.equal(report.panelsWrong, 0, 'pixels in the wrong panel');
                assert.ok(report.compared > 0.4 * width * height, `only ${report.compared} pixels compared`);
                assert.equal(report.statusMismatches, 0, JSON.stringify(report));
                assert.equal(report.depthMismatches, 0, JSON.stringify(report));
                assert.ok(report.stepsOffByMoreThanOne <= 0.01 * report.compared, JSON.stringify(report));
                assert.ok(report.fieldWorst < 1e-5, `slice field off by ${report.fieldWorst}`);
            });
        }

        test('the slice is empty past the poles and holds a circle just inside them', async () => {
            for (const sliceZ of [0.69, 0.71, -0.71, 1, -1]) {
                await setWidgetState(page, 'field-slicer', { sliceZ });
                const raw = await renderRaw(page, 'field-slicer', 128, 64);
                const sliceValues = raw.data.filter((_, i) => i % 4 === 0 && raw.data[i + 3] === 1);
                const inside = sliceValues.filter((f) => f < 0).length;
                if (Math.abs(sliceZ) > SLICER.radius) assert.equal(inside, 0, `z = ${sliceZ}: ${inside} pixels inside`);
                else assert.ok(inside > 0, `z = ${sliceZ}: the slice is empty`);
            }
        });

        for (const [name, sliceZ, width, height] of [['default', 0.3, 384, 192], ['centre', 0, 384, 192], ['empty', -0.8, 384, 192], ['narrow', 0.3, 200, 250]] as const) {
            test(`matches its golden image: ${name}`, async () => {
                await setWidgetState(page, 'field-slicer', { sliceZ });
                const image = await renderWidget(page, 'field-slicer', width, height);
                const result = checkGolden(`field-slicer-${name}`, image, TOLERANCE[backend], { canUpdate: backend === 'llvmpipe' });
                assert.ok(result.ok, result.message);
            });
        }

        test('the plane follows the slider by pointer and by keyboard', async () => {
            await page.reload();
            await waitForWidgets(page);
            const slider = page.locator('[data-widget="field-slicer"] input[type="range"]');
            const readout = page.locator('[data-widget="field-slicer"] output');
            await slider.scrollIntoViewIfNeeded();
            assert.match(await readout.textContent() ?? '', /radius 0\.632/);
            const box = (await slider.boundingBox())!;
            await page.mouse.move(box.x + box.width * 0.62, box.y + box.height / 2);
            await page.mouse.down();
            await page.mouse.move(box.x + box.width * 0.5, box.y + box.height / 2, { steps: 8 });
            await page.mouse.up();
            assert.match(await readout.textContent() ?? '', /radius 0\.(69|70)\d/);
            await slider.focus();
            await page.keyboard.press('End');
            assert.match(await readout.textContent() ?? '', /empty/);
            await page.keyboard.press('Home');
            assert.match(await readout.textContent() ?? '', /empty/);
            for (let i = 0; i < 100; i++) await page.keyboard.press('ArrowRight');
            assert.match(await readout.textContent() ?? '', /radius 0\.700/);
            assert.match(await page.locator('[data-widget="field-slicer"] .knob-label').textContent() ?? '', /^plane z = 0\.00$/);
        });

        test('a shader that fails to compile shows its mapped error in the figure', async () => {
            const message = await page.evaluate(async () => {
                const figure = document.querySelector<HTMLElement>('figure[data-widget="field-slicer"]')!;
                const widget = window.signedDistance.widgets.get(figure)! as unknown as { programSpec(): { scene: { segments: { lines: string[] }[] } }; invalidate(): void };
                const original = widget.programSpec.bind(widget);
                widget.programSpec = () => {
                    const spec = original();
                    const segments = spec.scene.segments.map((s, i) => (i === 0 ? { ...s, lines: [...s.lines, 'float broken() { return missingName; }'] } : s));
                    return { ...spec, scene: { ...spec.scene, segments } };
                };
                widget.invalidate();
                await new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
                widget.programSpec = original;
                return { state: figure.dataset.state, text: figure.querySelector('.stage-error pre')?.textContent };
            });
            assert.equal(message.state, 'error');
            assert.match(message.text ?? '', /^shaders\/scenes\/field-slicer\.frag:\d+: error: 'missingName' : undeclared identifier/);
        });
    });
}
