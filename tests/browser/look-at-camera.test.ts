// The look-at camera on both back ends: every pixel's march and Lambert term against the float64
// twin, goldens, the orbit by mouse, touch and keys, the focal slider and its field of view, the
// highlighted ray in the outside view where the twin says it lands, the full-resolution frame after
// a drag, and the permalink.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import type { Page } from 'playwright-core';
import { PNG } from 'pngjs';
import { nextFrame, openPage, waitForWidget } from '../helpers/browser.ts';
import { behaviourTest, forEachBackend, goldenTests } from '../helpers/suite.ts';
import { marchAgreement, onBorder } from '../helpers/twin-compare.ts';
import { renderRaw, setWidgetState } from '../helpers/widgets.ts';
import { widgetState } from '../helpers/plane.ts';
import { LOOK, type Orbit, lambertOf, rayPath } from '../../lib/scenes/look-at-camera.ts';
import { projectInto, rayEnd } from '../../lib/scenes/outside-view.ts';
import { screenUv } from '../../lib/scenes/first-light.ts';
import { MARCH_STATUS_BY_CODE } from '../../lib/march.ts';
import type { Vec2 } from '../../lib/vec.ts';
import { SHIFT_FACTOR } from '../../widgets/parts/input.ts';

const WIDGET = 'look-at-camera';
const PAGE = 'levels/4-light.html';
const DEFAULTS = { azimuth: 35, elevation: 20, focal: 1.8, pickX: 0, pickY: -0.2 };
const canvas = (page: Page) => page.locator(`[data-widget="${WIDGET}"] canvas.stage-canvas`);

/** What the widget answers for its outside view's pixels as last painted (RGBA, rows top-down). */
type OutsideView = { outside: { pixels(): { width: number; height: number; data: Uint8ClampedArray } } };

/** The outside view's pixels as a 32-bit FNV-1a digest, so that a page sends a number, not half a million. */
function outsideDigest(figure: HTMLElement): number {
    let hash = 0x811c9dc5;
    for (const byte of (window.signedDistance.widgets.get(figure) as unknown as OutsideView).outside.pixels().data) hash = Math.imul(hash ^ byte, 0x01000193);
    return hash >>> 0;
}

const outsideFigure = (page: Page) => page.locator(`figure[data-widget="${WIDGET}"]`);

/** The outside view's digest after the next two frames. */
async function outsidePixels(page: Page): Promise<number> {
    await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
    return outsideFigure(page).evaluate(outsideDigest);
}

/** Whether the camera's frame governor counts it as moving (from a move until the rest that follows). */
function governorMoving(page: Page): Promise<boolean> {
    return page.evaluate((widget) => {
        const figure = document.querySelector<HTMLElement>(`figure[data-widget="${widget}"]`)!;
        return (window.signedDistance.widgets.get(figure) as unknown as { governor: { moving: boolean } }).governor.moving;
    }, WIDGET);
}

async function touchDrag(page: Page, from: Vec2, to: Vec2): Promise<void> {
    const session = await page.context().newCDPSession(page);
    await session.send('Emulation.setTouchEmulationEnabled', { enabled: true, maxTouchPoints: 1 });
    await session.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: [{ x: from[0], y: from[1] }] });
    for (let i = 1; i <= 6; i++) {
        const t = i / 6;
        await session.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: [{ x: from[0] + (to[0] - from[0]) * t, y: from[1] + (to[1] - from[1]) * t }] });
    }
    await session.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await session.detach();
}

forEachBackend('look-at camera', PAGE, (session) => {
    for (const [name, orbit] of [
        ['the default camera', { azimuth: 35, elevation: 20, focal: 1.8 }],
        ['a high camera with a wide lens', { azimuth: -120, elevation: 55, focal: 0.8 }],
    ] as [string, Orbit][]) {
        test(`every pixel's march and Lambert term agree with the twin away from silhouettes: ${name}`, async () => {
            await setWidgetState(session.page, WIDGET, orbit);
            const [width, height] = [160, 120];
            const raw = await renderRaw(session.page, WIDGET, width, height);
            const twin = Array.from({ length: width * height }, (_, i) => rayPath(orbit, screenUv([(i % width) + 0.5, Math.floor(i / width) + 0.5], [width, height])));
            const report = { compared: 0, hitDisagreements: 0, depthMismatches: 0, worstLambert: 0 };
            for (let y = 1; y < height - 1; y++) {
                for (let x = 1; x < width - 1; x++) {
                    const i = y * width + x;
                    // Masked: silhouettes, and pixels where the twin's march lands near another surface (a different albedo or normal).
                    const march = twin[i].march;
                    if (onBorder(width, height, x, y, (nx, ny) => {
                        const other = twin[ny * width + nx].march;
                        return other.status !== march.status || Math.abs(other.t - march.t) > 0.05 * march.t;
                    })) continue;
                    report.compared++;
                    const [t, steps, status, lambert] = raw.data.slice(i * 4, i * 4 + 4);
                    const agreement = marchAgreement(t, steps, status, march, LOOK.march.epsilon);
                    const hit = MARCH_STATUS_BY_CODE[status] === 'hit';
                    if (!agreement.hit) report.hitDisagreements++;
                    else if (hit && !agreement.depth) report.depthMismatches++;
                    else if (hit) report.worstLambert = Math.max(report.worstLambert, Math.abs(lambert - lambertOf(twin[i])));
                }
            }
            assert.ok(report.compared > 0.7 * width * height, JSON.stringify(report));
            assert.ok(report.hitDisagreements <= 0.001 * report.compared, JSON.stringify(report));
            assert.equal(report.depthMismatches, 0, JSON.stringify(report));
            assert.ok(report.worstLambert < 2e-3, JSON.stringify(report));
        });
    }

    goldenTests(session, WIDGET, [
        ['default', DEFAULTS, [240, 180]],
        ['high-wide', { ...DEFAULTS, azimuth: -120, elevation: 55, focal: 0.8, pickX: 0.4, pickY: 0.1 }, [240, 180]],
    ]);

    behaviourTest(session, 'a mouse drag, a touch drag and the arrow keys orbit the camera; the elevation stays in its range', async () => {
        await setWidgetState(session.page, WIDGET, DEFAULTS);
        await canvas(session.page).scrollIntoViewIfNeeded();
        const box = (await canvas(session.page).boundingBox())!;
        const centre: Vec2 = [box.x + box.width / 2, box.y + box.height / 2];
        await session.page.mouse.move(...centre);
        await session.page.mouse.down();
        await session.page.mouse.move(centre[0] - 50, centre[1] + 25, { steps: 5 });
        await session.page.mouse.up();
        let state = await widgetState(session.page, WIDGET);
        assert.ok(Math.abs((state.azimuth as number) - (35 + 50 * 0.4)) < 2.5, JSON.stringify(state));
        assert.ok(Math.abs((state.elevation as number) - (20 + 25 * 0.4)) < 2.5, JSON.stringify(state));
        await setWidgetState(session.page, WIDGET, DEFAULTS);
        await touchDrag(session.page, centre, [centre[0] + 40, centre[1]]);
        state = await widgetState(session.page, WIDGET);
        assert.ok(Math.abs((state.azimuth as number) - (35 - 40 * 0.4)) < 2.5, JSON.stringify(state));
        await setWidgetState(session.page, WIDGET, DEFAULTS);
        await canvas(session.page).focus();
        await session.page.keyboard.press('ArrowLeft');
        await session.page.keyboard.press('Shift+ArrowUp');
        assert.deepEqual(await widgetState(session.page, WIDGET), { ...DEFAULTS, azimuth: 40, elevation: 20 + SHIFT_FACTOR * 5 });
        for (let i = 0; i < 20; i++) await session.page.keyboard.press('Shift+ArrowUp');
        assert.equal((await widgetState(session.page, WIDGET)).elevation, LOOK.elevationRange[1]);
        await setWidgetState(session.page, WIDGET, { azimuth: 178 });
        await session.page.keyboard.press('ArrowLeft');
        assert.equal((await widgetState(session.page, WIDGET)).azimuth, -177);
    });

    test('pointing at a pixel picks it, and the outside view draws its ray landing where the twin says', async () => {
        await setWidgetState(session.page, WIDGET, DEFAULTS);
        await canvas(session.page).scrollIntoViewIfNeeded();
        const box = (await canvas(session.page).boundingBox())!;
        await session.page.mouse.move(box.x + 0.3 * box.width, box.y + 0.8 * box.height);
        const state = await widgetState(session.page, WIDGET);
        const expected = screenUv([0.3 * box.width, 0.2 * box.height], [box.width, box.height]);
        assert.ok(Math.abs((state.pickX as number) - expected[0]) < 1e-6 && Math.abs((state.pickY as number) - expected[1]) < 1e-6, JSON.stringify(state));
        const path = rayPath(DEFAULTS, [state.pickX as number, state.pickY as number]);
        assert.equal(path.march.status, 'hit');
        await session.page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
        const end = rayEnd(path);
        const landing = { x: 0, y: 0, depth: 0 };
        assert.ok(projectInto(end[0], end[1], end[2], landing), 'the landing point is in front of the observer');
        const colour = await outsideFigure(session.page).evaluate((figure: HTMLElement, at) => {
            const { width, height, data } = (window.signedDistance.widgets.get(figure) as unknown as OutsideView).outside.pixels();
            const unit = Math.min(width, height) / 2;
            const [x, y] = [Math.round(width / 2 + at.x * unit), Math.round(height / 2 - at.y * unit)];
            return Array.from(data.subarray((y * width + x) * 4, (y * width + x) * 4 + 4));
        }, landing);
        assert.ok(colour[1] > 200 && colour[0] < 180, `the highlighted ray's landing point is ${colour}`);
        // The pointer leaves the picture, so that scrolling to the outside view does not hover a new pixel.
        await session.page.mouse.move(1, 1);
        await session.page.locator(`[data-widget="${WIDGET}"] canvas.outside-view`).focus();
        const before = await widgetState(session.page, WIDGET);
        await session.page.keyboard.press('ArrowRight');
        await session.page.keyboard.press('Shift+ArrowUp');
        const moved = await widgetState(session.page, WIDGET);
        assert.ok(Math.abs((moved.pickX as number) - (before.pickX as number) - 0.05) < 1e-9 && Math.abs((moved.pickY as number) - (before.pickY as number) - 0.25) < 1e-9, JSON.stringify({ before, moved }));
    });

    behaviourTest(session, 'the focal slider shows its field of view; after a drag the picture is drawn at full resolution', async () => {
        await setWidgetState(session.page, WIDGET, DEFAULTS);
        const figure = session.page.locator(`[data-widget="${WIDGET}"]`);
        const slider = figure.getByLabel('focal length');
        await slider.focus();
        await session.page.keyboard.press('End');
        assert.equal((await widgetState(session.page, WIDGET)).focal, LOOK.focalRange[1]);
        assert.match(await figure.locator('output').textContent() ?? '', /^Field of view 28° across the shorter side/);
        const box = (await canvas(session.page).boundingBox())!;
        await session.page.mouse.move(box.x + 100, box.y + 100);
        await session.page.mouse.down();
        for (let i = 0; i < 12; i++) await session.page.mouse.move(box.x + 100 + 10 * i, box.y + 100);
        await session.page.mouse.up();
        // The frame after the motion stops is drawn at full resolution, however small the moving ones were.
        await session.page.waitForFunction(() => {
            const c = document.querySelector<HTMLCanvasElement>('[data-widget="look-at-camera"] canvas.stage-canvas')!;
            return c.width === Math.round(c.clientWidth * devicePixelRatio) && c.height === Math.round(c.clientHeight * devicePixelRatio);
        }, undefined, { timeout: 10_000 });
    });

    behaviourTest(session, 'while the camera moves the outside view leaves out the grid rays’ spheres; at rest it draws them, as a link to that camera does', async () => {
        await setWidgetState(session.page, WIDGET, DEFAULTS);
        await canvas(session.page).scrollIntoViewIfNeeded();
        await outsidePixels(session.page);
        // The key's frame is the first animation frame after it. The view is read before moving is asked: the camera
        // rests only once, so a view read while it still moves after the read was drawn moving.
        await session.page.evaluate(async (widget) => {
            const figure = document.querySelector<HTMLElement>(`figure[data-widget="${widget}"]`)!;
            figure.querySelector('canvas.stage-canvas')!.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowLeft', bubbles: true }));
            await new Promise((resolve) => requestAnimationFrame(resolve));
        }, WIDGET);
        const movingDigest = await outsideFigure(session.page).evaluate(outsideDigest);
        assert.ok(await governorMoving(session.page), 'the view after the key was drawn while the camera moved');
        const turned = await widgetState(session.page, WIDGET);
        assert.equal(turned.azimuth, DEFAULTS.azimuth + 5);
        await session.page.waitForFunction((widget) => {
            const figure = document.querySelector<HTMLElement>(`figure[data-widget="${widget}"]`)!;
            return !(window.signedDistance.widgets.get(figure) as unknown as { governor: { moving: boolean } }).governor.moving;
        }, WIDGET);
        const rested = await outsidePixels(session.page);
        assert.notEqual(movingDigest, rested, 'the view at rest adds the spheres');
        const { page: linked } = await openPage(session.browser, `${session.site.url}${PAGE}#${WIDGET}?azimuth=${turned.azimuth}&elevation=${turned.elevation}&focal=${turned.focal}&pickX=${turned.pickX}&pickY=${turned.pickY}`);
        await waitForWidget(linked, WIDGET);
        const opened = await outsidePixels(linked);
        await linked.close();
        assert.equal(rested, opened, 'the view at rest against the one a link to the same camera opens with');
    });

    test('the outside view on screen keeps the scene, drawn once, under every camera the reader moves to', async () => {
        await setWidgetState(session.page, WIDGET, DEFAULTS);
        const view = session.page.locator(`figure[data-widget="${WIDGET}"] canvas.outside-view`);
        await view.scrollIntoViewIfNeeded();
        const rest = async () => {
            await session.page.waitForFunction((widget) => {
                const figure = document.querySelector<HTMLElement>(`figure[data-widget="${widget}"]`)!;
                return !(window.signedDistance.widgets.get(figure) as unknown as { governor: { moving: boolean } }).governor.moving;
            }, WIDGET);
            await nextFrame(session.page);
            return PNG.sync.read(await view.screenshot());
        };
        // The box's edges are the view's only blue: the scene is drawn once and copied under every frame's shapes.
        const boxPixels = (png: PNG) => {
            let count = 0;
            for (let i = 0; i < png.data.length; i += 4) if (png.data[i + 2] > 170 && png.data[i] < 150 && png.data[i + 2] > png.data[i + 1] + 30) count++;
            return count;
        };
        const seen: number[] = [];
        for (const azimuth of [DEFAULTS.azimuth + 40, -150, DEFAULTS.azimuth]) {
            await setWidgetState(session.page, WIDGET, { azimuth });
            seen.push(boxPixels(await rest()));
        }
        assert.ok(seen.every((count) => count > 40), `the box's pixels on screen at each camera: ${seen}`);
    });

    behaviourTest(session, 'the outside view is drawn by a program of its own, listed in the code panel, and repaints the same after its context is lost', async () => {
        await setWidgetState(session.page, WIDGET, DEFAULTS);
        await canvas(session.page).scrollIntoViewIfNeeded();
        const before = await outsidePixels(session.page);
        const view = session.page.locator(`[data-widget="${WIDGET}"] canvas.outside-view`);
        await view.evaluate(async (node: HTMLCanvasElement) => {
            const lose = node.getContext('webgl2')!.getExtension('WEBGL_lose_context')!;
            const lost = new Promise((resolve) => node.addEventListener('webglcontextlost', resolve, { once: true }));
            lose.loseContext();
            await lost;
            await new Promise((resolve) => setTimeout(resolve, 0)); // the loss may be undone once its dispatch returned
            const restored = new Promise((resolve) => node.addEventListener('webglcontextrestored', resolve, { once: true }));
            lose.restoreContext();
            await restored;
        });
        assert.equal(await outsidePixels(session.page), before, 'the view after its context came back');
        const panel = session.page.locator(`[data-widget="${WIDGET}"] details.code-panel`);
        await panel.locator('summary').click();
        // A file its includes split comes in more than one block.
        for (const file of ['draw/shapes.vert', 'draw/shapes.frag', 'sdf/sdCircle.glsl', 'sdf/sdSegment.glsl']) {
            await panel.locator('.code-file-name', { hasText: `outside view: shaders/${file}` }).first().waitFor({ timeout: 5000 });
        }
        assert.match(await panel.locator('summary').textContent() ?? '', /outside view: 4 files/);
        await panel.locator('summary').click();
    });

    behaviourTest(session, 'a permalink restores the orbit, the focal length and the highlighted pixel, and its outside view is, pixel for pixel, the one a reader reached them by; nothing went to the console', async () => {
        const linkedState = { azimuth: -90, elevation: 40, focal: 2.5, pickX: 0.25, pickY: 0.1 };
        // Here the camera moves first and the picked pixel after it, as a reader's orbit and hover come.
        await setWidgetState(session.page, WIDGET, DEFAULTS);
        await outsidePixels(session.page);
        await setWidgetState(session.page, WIDGET, { ...linkedState, pickX: DEFAULTS.pickX, pickY: DEFAULTS.pickY });
        const beforePick = await outsidePixels(session.page);
        await setWidgetState(session.page, WIDGET, linkedState);
        const reached = await outsidePixels(session.page);
        const hash = `#${WIDGET}?azimuth=-90&elevation=40&focal=2.5&pickX=0.25&pickY=0.1`;
        const { page: linked, problems: linkedProblems } = await openPage(session.browser, `${session.site.url}${PAGE}${hash}`);
        await waitForWidget(linked, WIDGET);
        assert.deepEqual(await widgetState(linked, WIDGET), linkedState);
        const opened = await outsidePixels(linked);
        await linked.close();
        assert.notEqual(reached, beforePick, 'moving the picked pixel repaints its ray');
        assert.equal(reached, opened, 'the outside view reached against the one the link opens with');
        assert.deepEqual(linkedProblems.console, []);
        assert.deepEqual(session.problems.console, []);
    });
});
