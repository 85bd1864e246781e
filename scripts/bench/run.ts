// npm run bench: every march row, the float32 extremes, the hit depth, every widget and the hero's
// frame governor, measured on headless llvmpipe in one run, written to bench/REPORT.md and
// bench/error-vs-time.svg; then the companion benchmarks (./companions.ts), which write their own
// files and are linked from the report. Each pass's seconds go into the report.
import { writeFileSync } from 'node:fs';
import { cpus, loadavg } from 'node:os';
import { join } from 'node:path';
import { launch, openPage } from '../../tests/helpers/browser.ts';
import { PAGES } from '../../tests/helpers/pages.ts';
import { runCompanions } from './companions.ts';
import { measureGovernor } from './governor.ts';
import { measureHitDepth } from './hit-depth.ts';
import { FRAMES, HEIGHT, WIDTH, measureAllRows } from './march-rows.ts';
import { errorVersusTimePlot } from './plot.ts';
import { type Pass, writeReport } from './report.ts';
import { measureCameraInside, measureFarSpheres } from './targets.ts';
import { measureWidgets } from './widgets.ts';

type Served = { url: string; close(): Promise<void> };
const HEADLINE_STEPS = 512;

/** startedAt: when node scripts/bench.mjs started (Date.now()); built: the seconds it took to build the site and the test pages. */
export async function runBench(root: string, site: Served, pages: Served, startedAt: number, built: number): Promise<void> {
    const loadAtStart = loadavg()[0];
    const passes: Pass[] = [{ name: 'build', seconds: built }];
    const log = (line: string) => console.log(`${((Date.now() - startedAt) / 1000).toFixed(0).padStart(4)} s ${line}`);
    const pass = async <T>(name: string, work: () => Promise<T> | T): Promise<T> => {
        log(name);
        const started = Date.now();
        const result = await work();
        passes.push({ name, seconds: (Date.now() - started) / 1000 });
        return result;
    };
    const browser = await launch('llvmpipe');
    try {
        const marches = await pass('march rows and float32 extremes', async () => {
            const { page, problems } = await openPage(browser, pages.url + 'march-rays.html');
            await page.waitForFunction(() => typeof window.marchRays === 'function');
            const renderer = await page.evaluate(() => window.renderer());
            if (!/llvmpipe/.test(renderer)) throw new Error(`the benchmark runs on llvmpipe, not on ${renderer}`);
            log(`  on ${renderer}`);
            const measured = { renderer, rows: await measureAllRows(page, log), far: await measureFarSpheres(page), inside: await measureCameraInside(page) };
            if (problems.console.length > 0) throw new Error(`the march page logged: ${problems.console.join('; ')}`);
            await page.close();
            return measured;
        });
        const hitDepth = await pass('hit depth in the twin', measureHitDepth);
        const widgets = await pass('widgets', () => measureWidgets(browser, site.url, PAGES, log));
        const governor = await pass('the hero\'s governor', () => measureGovernor(browser, site.url));
        const companions = await pass('companion files', () => runCompanions(root, browser, pages.url, log));
        const { renderer, rows, far, inside } = marches;
        writeFileSync(join(root, 'bench/REPORT.md'), writeReport({
            date: new Date().toISOString().slice(0, 16).replace('T', ' ') + ' UTC', renderer, width: WIDTH, height: HEIGHT, frames: FRAMES,
            seconds: (Date.now() - startedAt) / 1000, passes, load: { start: loadAtStart, end: loadavg()[0], cores: cpus().length },
            rows, far, inside, widgets, governor, hitDepth, companions, headlineSteps: HEADLINE_STEPS,
        }));
        writeFileSync(join(root, 'bench/error-vs-time.svg'), errorVersusTimePlot(rows, HEADLINE_STEPS));
        log('wrote bench/REPORT.md and bench/error-vs-time.svg');
    } finally {
        await browser.close();
    }
}
