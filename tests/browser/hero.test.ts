// The landing hero on both back ends: ready on load; its primary march and sunlight against the
// float64 twin at pixel centres; golden images at two held moments; a permalink that holds one
// moment; the animation moving, and standing still under prefers-reduced-motion; the pause button.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import type { Page } from 'playwright-core';
import { nextFrame, openPage, waitForWidgets } from '../helpers/browser.ts';
import { compareImages } from '../helpers/images.ts';
import { behaviourTest, forEachBackend, goldenTests } from '../helpers/suite.ts';
import { marchAgreement, onBorder } from '../helpers/twin-compare.ts';
import { renderRaw, renderWidget, setWidgetState } from '../helpers/widgets.ts';
import { HERO, heroMap, heroPixelRay, heroSunlight } from '../../lib/scenes/hero.ts';
import { type MarchResult, raymarch } from '../../lib/march.ts';

type HeroState = { paused: boolean; time: number };

/** The moment on screen, which moves while the state (where playing started) holds still. */
function heroMoment(page: Page): Promise<number> {
    return page.evaluate(() => {
        const figure = document.querySelector<HTMLElement>('figure[data-widget="hero"]')!;
        return (window.signedDistance.widgets.get(figure) as unknown as { moment(): number }).moment();
    });
}

function heroState(page: Page): Promise<HeroState> {
    return page.evaluate(() => {
        const figure = document.querySelector<HTMLElement>('figure[data-widget="hero"]')!;
        return { ...window.signedDistance.widgets.get(figure)!.state } as unknown as HeroState;
    });
}

/** The GPU's primary march and sunlight against the twin; a one-pixel band at silhouettes is masked. */
async function compareWithTwin(page: Page, time: number, width: number, height: number) {
    await setWidgetState(page, 'hero', { paused: true, time });
    const raw = await renderRaw(page, 'hero', width, height);
    const map = heroMap(time);
    const twin: { ro: readonly number[]; rd: readonly number[]; march: MarchResult }[] = [];
    for (let y = 0; y < height; y++) {
        for (let x = 0; x < width; x++) {
            const { ro, rd } = heroPixelRay([x + 0.5, y + 0.5], [width, height]);
            twin.push({ ro, rd, march: raymarch(map, ro, rd, HERO.march) });
        }
    }
    const statusAt = (x: number, y: number) => twin[y * width + x].march.status;
    const report = { compared: 0, masked: 0, hits: 0, statusMismatches: 0, depthMismatches: 0, stepsOffByMoreThanOne: 0, sunlightOff: 0, sunlightWorst: 0 };
    for (let y = 0; y < height; y++) {
        for (let x = 0; x < width; x++) {
            const i = y * width + x;
            const [t, steps, status, sunlight] = raw.data.slice(i * 4, i * 4 + 4);
            const { ro, rd, march } = twin[i];
            if (onBorder(width, height, x, y, (nx, ny) => statusAt(nx, ny) !== march.status)) {
                report.masked++;
                continue;
            }
            report.compared++;
            const agrees = marchAgreement(t, steps, status, march, HERO.march.epsilon);
            if (!agrees.status) {
                report.statusMismatches++;
                continue;
            }
            if (march.status !== 'hit') continue;
            report.hits++;
            if (!agrees.depth) report.depthMismatches++;
            if (!agrees.steps) report.stepsOffByMoreThanOne++;
            const expected = heroSunlight(time, ro as never, rd as never, march.t);
            const off = Math.abs(sunlight - expected);
            report.sunlightWorst = Math.max(report.sunlightWorst, off);
            if (off > 0.02) report.sunlightOff++;
        }
    }
    return report;
}

forEachBackend('landing hero', 'index.html', (session) => {
    test('the hero is ready and animating on load', async () => {
        assert.equal(await session.page.locator('figure[data-widget="hero"]').getAttribute('data-state'), 'ready');
        assert.equal((await heroState(session.page)).paused, false);
    });

    test('the picture changes between two moments while it animates', async () => {
        await setWidgetState(session.page, 'hero', { paused: false });
        const first = await renderWidget(session.page, 'hero', 160, 80);
        await session.page.waitForTimeout(600);
        const second = await renderWidget(session.page, 'hero', 160, 80);
        const comparison = compareImages(second, first, { channel: 2, outlierShare: 0 });
        assert.ok(comparison.outliers > 100, `only ${comparison.outliers} pixels changed`);
        const state = await heroState(session.page);
        const moment = await heroMoment(session.page);
        await session.page.waitForTimeout(300);
        assert.deepEqual(await heroState(session.page), state, 'the state holds still while the picture plays');
        assert.ok(await heroMoment(session.page) > moment, 'the moment on screen moves on');
    });

    for (const [time, width, height] of [[HERO.stillTime, 128, 64], [15, 96, 72]]) {
        test(`the primary march and its sunlight match the float64 twin at pixel centres (time ${time}, ${width}×${height})`, async (t) => {
            const report = await compareWithTwin(session.page, time, width, height);
            const detail = JSON.stringify(report);
            t.diagnostic(detail);
            assert.ok(report.compared > 0.7 * width * height, detail);
            assert.ok(report.hits > 0.4 * report.compared, detail);
            assert.equal(report.statusMismatches, 0, detail);
            assert.equal(report.depthMismatches, 0, detail);
            assert.ok(report.stepsOffByMoreThanOne <= 0.01 * report.hits, detail);
            assert.ok(report.sunlightOff <= 0.01 * report.hits, detail);
        });
    }

    goldenTests(session, 'hero', [
        ['still', { paused: true, time: HERO.stillTime }, [384, 192]], ['apart', { paused: true, time: 15 }, [384, 192]], ['phone', { paused: true, time: 21 }, [240, 180]],
    ]);

    behaviourTest(session, 'a permalink holds one exact moment, still', async () => {
        const { page: held, problems: heldProblems } = await openPage(session.browser, `${session.site.url}index.html#hero?paused=1&time=15`);
        await waitForWidgets(held);
        assert.deepEqual(await heroState(held), { paused: true, time: 15 });
        const first = await renderWidget(held, 'hero', 96, 48);
        await held.waitForTimeout(400);
        const second = await renderWidget(held, 'hero', 96, 48);
        assert.equal(compareImages(second, first, { channel: 0, outlierShare: 0 }).outliers, 0);
        assert.deepEqual(heldProblems.console, []);
        await held.close();
    });

    behaviourTest(session, 'under prefers-reduced-motion it draws one still frame at the chosen moment', async () => {
        const context = await session.browser.newContext({ reducedMotion: 'reduce', viewport: { width: 1100, height: 900 } });
        const still = await context.newPage();
        await still.goto(`${session.site.url}index.html`);
        await waitForWidgets(still);
        assert.deepEqual(await heroState(still), { paused: true, time: HERO.stillTime });
        const first = await renderWidget(still, 'hero', 96, 48);
        await still.waitForTimeout(600);
        const second = await renderWidget(still, 'hero', 96, 48);
        assert.equal(compareImages(second, first, { channel: 0, outlierShare: 0 }).outliers, 0);
        assert.match(await still.locator('[data-widget="hero"] output').textContent() ?? '', /reduced motion/);
        await context.close();
    });

    behaviourTest(session, 'turning on reduced motion while it plays stops it at the chosen moment', async () => {
        await setWidgetState(session.page, 'hero', { paused: false });
        // Media query lists hear a change oldest first, so once this new one has heard it the widget's has too.
        const emulate = async (reducedMotion: 'reduce' | 'no-preference') => {
            await session.page.evaluate(() => {
                const heard = new Promise((resolve) => matchMedia('(prefers-reduced-motion: reduce)').addEventListener('change', resolve, { once: true }));
                Object.assign(window, { motionChangeHeard: heard });
            });
            await session.page.emulateMedia({ reducedMotion });
            await session.page.evaluate(() => (window as unknown as { motionChangeHeard: Promise<unknown> }).motionChangeHeard);
        };
        await emulate('reduce');
        assert.deepEqual(await heroState(session.page), { paused: true, time: HERO.stillTime });
        await emulate('no-preference');
        assert.deepEqual(await heroState(session.page), { paused: true, time: HERO.stillTime }, 'it stays still until the reader presses Play');
    });

    behaviourTest(session, 'the pause button holds the moment on screen, and Play goes on from it, by pointer and by keyboard', async () => {
        await setWidgetState(session.page, 'hero', { paused: false });
        const button = session.page.locator('[data-widget="hero"] .knob-button');
        await button.click();
        const held = await heroState(session.page);
        assert.equal(held.paused, true);
        await nextFrame(session.page);
        assert.match(await button.textContent() ?? '', /Play/);
        await session.page.waitForTimeout(300);
        assert.equal(await heroMoment(session.page), held.time, 'the picture moved while paused');
        await button.focus();
        await session.page.keyboard.press('Space');
        assert.deepEqual(await heroState(session.page), { paused: false, time: held.time }, 'playing starts from the held moment');
        // A software back end under load may take a while to draw the next frame.
        await session.page.waitForFunction((heldTime) => {
            const figure = document.querySelector<HTMLElement>('figure[data-widget="hero"]')!;
            return (window.signedDistance.widgets.get(figure) as unknown as { moment(): number }).moment() !== heldTime;
        }, held.time, { timeout: 10_000 });
        const resumed = await heroMoment(session.page);
        assert.ok(resumed > held.time && resumed < held.time + 5, `resumed at ${resumed} from ${held.time}`);
        await setWidgetState(session.page, 'hero', { paused: true });
    });

    behaviourTest(session, 'the time slider moves the picture by keyboard', async () => {
        await setWidgetState(session.page, 'hero', { paused: true, time: 0 });
        const slider = session.page.locator('[data-widget="hero"] input[type="range"]');
        await slider.focus();
        for (let i = 0; i < 10; i++) await session.page.keyboard.press('ArrowRight');
        assert.ok(Math.abs((await heroState(session.page)).time - 0.5) < 1e-9);
        await nextFrame(session.page);
        assert.match(await session.page.locator('[data-widget="hero"] .knob-label').textContent() ?? '', /^time = 0\.5 s$/);
    });

    behaviourTest(session, 'moving the time slider while it plays pauses on the moment picked, and End shows the loop\'s end, 24.0 s', async () => {
        await setWidgetState(session.page, 'hero', { paused: false, time: 3 });
        const slider = session.page.locator('[data-widget="hero"] input[type="range"]');
        const label = session.page.locator('[data-widget="hero"] .knob-label');
        await slider.scrollIntoViewIfNeeded();
        const box = (await slider.boundingBox())!;
        await session.page.mouse.move(box.x + box.width * 0.3, box.y + box.height / 2);
        await session.page.mouse.down();
        await session.page.mouse.move(box.x + box.width * 0.5, box.y + box.height / 2, { steps: 6 });
        await session.page.mouse.up();
        const picked = await heroState(session.page);
        assert.equal(picked.paused, true);
        assert.ok(Math.abs(picked.time - 12) < 0.5, `picked ${picked.time}`);
        await session.page.waitForTimeout(400);
        assert.equal(await heroMoment(session.page), picked.time, 'the picked moment ran away');
        await nextFrame(session.page);
        assert.equal(await label.textContent(), `time = ${picked.time.toFixed(1)} s`);

        await setWidgetState(session.page, 'hero', { paused: false, time: 3 });
        await slider.focus();
        await session.page.keyboard.press('End');
        assert.deepEqual(await heroState(session.page), { paused: true, time: HERO.period });
        await session.page.waitForTimeout(300);
        await nextFrame(session.page); // a software back end under load may still be drawing it
        assert.equal(await label.textContent(), 'time = 24.0 s');
        // The end of the loop is its start: the same picture as 0.0 s.
        const end = await renderWidget(session.page, 'hero', 96, 48);
        await setWidgetState(session.page, 'hero', { paused: true, time: 0 });
        const start = await renderWidget(session.page, 'hero', 96, 48);
        assert.equal(compareImages(end, start, { channel: 0, outlierShare: 0 }).outliers, 0);
    });

    behaviourTest(session, 'Copy link while it plays saves the moment on screen, and the link opens there', async () => {
        await setWidgetState(session.page, 'hero', { paused: false, time: 3 });
        await session.page.waitForTimeout(1200);
        const before = await heroMoment(session.page);
        await session.page.locator('[data-widget="hero"]').getByRole('button', { name: 'Copy link' }).click();
        const after = await heroMoment(session.page);
        const hash = await session.page.evaluate(() => decodeURIComponent(location.hash));
        const saved = Number(new URLSearchParams(hash.split('?')[1]).get('time'));
        assert.ok(saved >= before - 1e-3 && saved <= after + 1e-3 && saved > 3.5, `saved ${saved}, on screen ${before}…${after}`);
        const { page: opened, problems } = await openPage(session.browser, await session.page.evaluate(() => location.href));
        await waitForWidgets(opened);
        const state = await heroState(opened);
        assert.equal(state.paused, false);
        assert.ok(Math.abs(state.time - saved) < 1e-3, JSON.stringify(state));
        assert.deepEqual(problems.console, []);
        await opened.close();
        await setWidgetState(session.page, 'hero', { paused: true });
    });
});
