// The stiff suite of Level 5's fields on the GPU, both back ends: the fractals at their extremes
// (iterations 1 and 15, power 1 and 16, a camera in the sponge's tunnel and in its solid, rays
// grazing the bulb from above its pole) and the reflections at offset 0. Every readback is finite:
// no NaN reaches the screen, and where the twin is certain (solid wall) the GPU agrees exactly.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import type { Page } from 'playwright-core';
import { forEachBackend } from '../helpers/suite.ts';
import { pageFloats } from '../helpers/transfer.ts';
import { renderRaw, setWidgetState } from '../helpers/widgets.ts';
import { FRACTALS } from '../../lib/scenes/fractals.ts';

const [WIDTH, HEIGHT] = [64, 32];
const FRACTAL_DEFAULTS = { fractal: 'mandelbulb', power: 8, bulbIterations: 8, spongeIterations: 4, lipschitz: 1.25, bounding: true, stepCost: false, yaw: 0.6, pitch: 0.45, distance: 2.7 };
const EXTREMES: [string, Record<string, unknown>][] = [
    ['the bulb at power 1, 1 iteration', { power: 1, bulbIterations: 1 }],
    ['the bulb at power 1, 15 iterations', { power: 1, bulbIterations: 15 }],
    ['the bulb at power 16, 1 iteration', { power: 16, bulbIterations: 1 }],
    ['the bulb at power 16, 15 iterations, f / 1', { power: 16, bulbIterations: 15, lipschitz: 1 }],
    ['the bulb grazed from above its pole, no bounding sphere', { pitch: 1.45, bounding: false }],
    ['the bulb with the camera inside it', { distance: 0.3 }],
    ['the sponge with 1 fold', { fractal: 'menger', spongeIterations: 1 }],
    ['the sponge with 6 folds, the camera in its tunnel', { fractal: 'menger', spongeIterations: 6, yaw: 0, pitch: 0, distance: 0.6 }],
];

/** The colour picture read back from a float target: what the canvas would show, before clamping. */
function colourFloats(page: Page, widget: string): Promise<number[]> {
    return pageFloats(page, ({ widget, width, height }) => {
        const figure = document.querySelector<HTMLElement>(`figure[data-widget="${widget}"]`)!;
        return window.signedDistance.widgets.get(figure)!.renderPixels(width, height, { float: true }).data as Float32Array;
    }, { widget, width: WIDTH, height: HEIGHT });
}

function assertColoursFinite(data: number[], name: string): void {
    const bad = data.findIndex((v) => !(Number.isFinite(v) && v >= 0 && v <= 1));
    assert.equal(bad, -1, `${name}: channel ${bad % 4} of pixel ${Math.floor(bad / 4)} is ${data[bad]}`);
}

forEachBackend('Level 5’s stiff cases', 'levels/5-worlds.html', (session) => {
    for (const [name, patch] of EXTREMES) {
        test(`${name}: every march ends finite within MAX_STEPS with a known status, and no colour is NaN`, async () => {
            await setWidgetState(session.page, 'fractals', { ...FRACTAL_DEFAULTS, ...patch });
            const raw = await renderRaw(session.page, 'fractals', WIDTH, HEIGHT);
            for (let i = 0; i < WIDTH * HEIGHT; i++) {
                const [t, steps, status] = raw.data.slice(i * 4, i * 4 + 3);
                assert.ok(Number.isFinite(t) && t >= 0, `pixel ${i}: t = ${t}`);
                assert.ok(Number.isInteger(steps) && steps >= 0 && steps <= FRACTALS.march.maxSteps, `pixel ${i}: ${steps} steps`);
                assert.ok([1, 2, 3].includes(status), `pixel ${i}: status ${status}`);
            }
            assertColoursFinite(await colourFloats(session.page, 'fractals'), name);
        });
    }

    test('a camera inside the sponge’s solid sees solid wall: every pixel a hit at t = 0 after one evaluation', async () => {
        await setWidgetState(session.page, 'fractals', { ...FRACTAL_DEFAULTS, fractal: 'menger', spongeIterations: 3, yaw: Math.PI / 4, pitch: 0.6155, distance: 1.65 });
        const raw = await renderRaw(session.page, 'fractals', WIDTH, HEIGHT);
        for (let i = 0; i < WIDTH * HEIGHT; i++) assert.deepEqual(raw.data.slice(i * 4, i * 4 + 3), [0, 1, 1], `pixel ${i}`);
        assertColoursFinite(await colourFloats(session.page, 'fractals'), 'inside the solid');
    });

    for (const [name, patch] of [
        ['offset 0, three bounces, the sphere traced', { bounces: 3, offset: 0, traced: true }],
        ['offset 0, three bounces, the sphere marched', { bounces: 3, offset: 0, traced: false }],
    ] as const) {
        test(`the reflections at ${name}: no colour is NaN and every count is finite`, async () => {
            await setWidgetState(session.page, 'reflections', patch);
            assertColoursFinite(await colourFloats(session.page, 'reflections'), name);
            const counts = await pageFloats(session.page, ({ width, height }) => {
                const figure = document.querySelector<HTMLElement>('figure[data-widget="reflections"]')!;
                return window.signedDistance.widgets.get(figure)!.renderPixels(width, height, { float: true, defines: { COST_OUTPUT: true } }).data as Float32Array;
            }, { width: WIDTH, height: HEIGHT });
            assert.ok(counts.every((c) => Number.isInteger(c) && c >= 0 && c <= 128 + 4), 'every count is a whole number of evaluations within MAX_STEPS + 4');
        });
    }
});
