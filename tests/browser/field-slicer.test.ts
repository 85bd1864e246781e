// The field slicer on both back ends: its pixels against the float64 twin at pixel centres and
// against golden images, its emptiness past the poles, its knob driven by hand, and a broken
// shader shown as a mapped error in the figure.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import type { Page } from 'playwright-core';
import { nextFrame, waitForWidget } from '../helpers/browser.ts';
import { behaviourTest, forEachBackend, goldenTests } from '../helpers/suite.ts';
import { marchAgreement, onBorder } from '../helpers/twin-compare.ts';
import { renderRaw, renderWidget, setWidgetState } from '../helpers/widgets.ts';
import { SLICER, type SlicerPixel, slicerPixel, slicerViewMap } from '../../lib/scenes/field-slicer.ts';
import { type MarchResult, raymarch } from '../../lib/march.ts';
import { sdSphere } from '../../lib/sdf.ts';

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
            if (onBorder(width, height, x, y, (nx, ny) => statusAt(nx, ny) !== march.status)) {
                report.masked++;
                continue;
            }
            report.compared++;
            const agrees = marchAgreement(r, g, b, march, SLICER.march.epsilon);
            if (!agrees.status) report.statusMismatches++;
            else if (march.status === 'hit') {
                if (!agrees.depth) report.depthMismatches++;
                if (!agrees.steps) report.stepsOffByMoreThanOne++;
            }
        }
    }
    return report;
}

forEachBackend('field slicer', 'levels/3-march.html', (session) => {
    for (const [sliceZ, width, height] of [[0.3, 192, 96], [-0.55, 192, 96], [0.45, 96, 120]]) {
        test(`matches the float64 twin at pixel centres (z = ${sliceZ}, ${width}×${height})`, async () => {
            const report = await compareWithTwin(session.page, sliceZ, width, height);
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
            await setWidgetState(session.page, 'field-slicer', { sliceZ });
            const raw = await renderRaw(session.page, 'field-slicer', 128, 64);
            const sliceValues = raw.data.filter((_, i) => i % 4 === 0 && raw.data[i + 3] === 1);
            const inside = sliceValues.filter((f) => f < 0).length;
            if (Math.abs(sliceZ) > SLICER.radius) assert.equal(inside, 0, `z = ${sliceZ}: ${inside} pixels inside`);
            else assert.ok(inside > 0, `z = ${sliceZ}: the slice is empty`);
        }
    });

    goldenTests(session, 'field-slicer', [
        ['default', { sliceZ: 0.3 }, [384, 192]], ['centre', { sliceZ: 0 }, [384, 192]], ['empty', { sliceZ: -0.8 }, [384, 192]], ['narrow', { sliceZ: 0.3 }, [200, 250]],
    ]);

    behaviourTest(session, 'the plane follows the slider by pointer and by keyboard', async () => {
        await session.page.reload();
        await waitForWidget(session.page, 'field-slicer');
        const slider = session.page.locator('[data-widget="field-slicer"] input[type="range"]');
        const readout = session.page.locator('[data-widget="field-slicer"] output');
        await slider.scrollIntoViewIfNeeded();
        assert.match(await readout.textContent() ?? '', /radius 0\.632/);
        const box = (await slider.boundingBox())!;
        await session.page.mouse.move(box.x + box.width * 0.62, box.y + box.height / 2);
        await session.page.mouse.down();
        await session.page.mouse.move(box.x + box.width * 0.5, box.y + box.height / 2, { steps: 8 });
        await session.page.mouse.up();
        await nextFrame(session.page);
        assert.match(await readout.textContent() ?? '', /radius 0\.(69|70)\d/);
        await slider.focus();
        await session.page.keyboard.press('End');
        await nextFrame(session.page);
        assert.match(await readout.textContent() ?? '', /empty/);
        await session.page.keyboard.press('Home');
        await nextFrame(session.page);
        assert.match(await readout.textContent() ?? '', /empty/);
        for (let i = 0; i < 100; i++) await session.page.keyboard.press('ArrowRight');
        await nextFrame(session.page);
        assert.match(await readout.textContent() ?? '', /radius 0\.700/);
        assert.match(await session.page.locator('[data-widget="field-slicer"] .knob-label').textContent() ?? '', /^plane z = 0\.00$/);
    });

    test('a shader that fails to compile shows its mapped error in the figure', async () => {
        // A fresh page: a program already built for this state would be found again, not compiled.
        await session.page.reload();
        await waitForWidget(session.page, 'field-slicer');
        const message = await session.page.evaluate(async () => {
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

    behaviourTest(session, 'at the pole the readout names the single point the slice still draws, and past it nothing', async () => {
        await session.page.reload();
        await waitForWidget(session.page, 'field-slicer');
        const slider = session.page.locator('[data-widget="field-slicer"] input[type="range"]');
        const readout = session.page.locator('[data-widget="field-slicer"] output');
        await slider.focus();
        await session.page.keyboard.press('End');
        for (const [presses, z, words] of [[30, 0.7, /^slice: a single point/], [1, 0.69, /^slice: a circle of radius 0\.118$/], [1, 0.68, /radius 0\.166$/]] as const) {
            for (let i = 0; i < presses; i++) await session.page.keyboard.press('ArrowLeft');
            const raw = await renderRaw(session.page, 'field-slicer', 128, 64);
            const slice = raw.data.filter((_, i) => i % 4 === 0 && raw.data[i + 3] === 1);
            // The slice panel's pixels are 2.4 / 64 field units: the smallest value says how close the outline comes.
            const nearest = Math.min(...slice.map(Math.abs));
            await nextFrame(session.page);
            assert.match(await readout.textContent() ?? '', words, `z = ${z}`);
            if (z === 0.7) assert.ok(nearest < 0.5 * 2.4 / 64 && slice.every((f) => f >= 0), `z = ${z}: nearest ${nearest}`);
            else assert.ok(slice.some((f) => f < 0), `z = ${z}: no pixel inside`);
        }
    });

    test('at both ends of the slider the plane stays inside the 3D panel, whose rim keeps the background', async () => {
        await session.page.reload();
        await waitForWidget(session.page, 'field-slicer');
        const slider = session.page.locator('[data-widget="field-slicer"] input[type="range"]');
        await slider.focus();
        for (const [key, size] of [['Home', [192, 96]], ['End', [192, 96]], ['Home', [100, 160]], ['End', [100, 160]]] as const) {
            await session.page.keyboard.press(key);
            const [width, height] = size;
            const image = await renderWidget(session.page, 'field-slicer', width, height);
            const wide = width >= 1.5 * height;
            // The view panel in image rows (top-down): the left half when wide, the top half when stacked.
            const [panelWidth, panelHeight] = wide ? [width / 2, height] : [width, height / 2];
            let touched = 0;
            for (let y = 0; y < panelHeight - 1; y++) {
                for (let x = 0; x < panelWidth - 1; x++) {
                    if (x > 1 && y > 1 && x < panelWidth - 3 && y < panelHeight - 3) continue;
                    const i = (y * width + x) * 4;
                    const [r, g, b] = image.data.slice(i, i + 3);
                    if (Math.abs(r - 14) > 3 || Math.abs(g - 16) > 3 || Math.abs(b - 21) > 3) touched++;
                }
            }
            assert.equal(touched, 0, `${key} at ${width}×${height}: the plane reaches the panel's rim at ${touched} pixels`);
        }
    });
});
