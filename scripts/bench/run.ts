// npm run bench: every march row, the float32 extremes and every widget, measured on headless
// llvmpipe in one run, written to bench/REPORT.md and bench/error-vs-time.svg; then the companion
// benchmarks (./companions.ts), which write their own files and are linked from the report.
import { writeFileSync } from 'node:fs';
import { cpus, loadavg } from 'node:os';
import { join } from 'node:path';
import { launch, openPage } from '../../tests/helpers/browser.ts';
import { FRAMES, HEIGHT, WIDTH, measureAllRows } from './march-rows.ts';
import { errorVersusTimePlot } from './plot.ts';
import { writeReport } from './report.ts';
import { measureCameraInside, measureFarSpheres } from './targets.ts';
import { PAGES } from '../../tests/helpers/pages.ts';
import { measureWidgets } from './widgets.ts';
import { measureHitDepth } from './hit-depth.ts';
import { runCompanions } from './companions.ts';
import { measureGovernor } from './governor.ts';
import { measureRasterThreads } from './raster-threads.ts';
import { cpuTimes, stealShare } from './cpu-steal.ts';

type Served = { url: string; close(): Promise<void> };
const HEADLINE_STEPS = 512;

export async function runBench(root: string, site: Served, pages: Served): Promise<void> {
    const started = Date.now();
    const loadAtStart = loadavg()[0];
    const timesAtStart = cpuTimes();
    const log = (line: string) => console.log(`${((Date.now() - started) / 1000).toFixed(0).padStart(4)} s ${line}`);
    const browser = await launch('llvmpipe');
    try {
        const { page, problems } = await openPage(browser, pages.url + 'march-rays.html');
        await page.waitForFunction(() => typeof window.marchRays === 'function');
        const renderer = await page.evaluate(() => window.renderer());
        if (!/llvmpipe/.test(renderer)) throw new Error(`the benchmark runs on llvmpipe, not on ${renderer}`);
        log(`march rows on ${renderer}`);
        const rows = await measureAllRows(page, log);
        const far = await measureFarSpheres(page);
        const inside = await measureCameraInside(page);
        if (problems.console.length > 0) throw new Error(`the march page logged: ${problems.console.join('; ')}`);
        await page.close();
        log('hit depth in the twin');
        const hitDepth = measureHitDepth();
        log('widgets');
        const widgets = await measureWidgets(browser, site.url, PAGES, log);
        log('the bare frame by rasterizer threads');
        const threads = await measureRasterThreads(site.url);
        log('the frame governor in the hero');
        const governor = await measureGovernor(browser, site.url);
        const companions = await runCompanions(root, browser, pages.url, log);
        const results = {
            date: new Date().toISOString().slice(0, 16).replace('T', ' ') + ' UTC', renderer, width: WIDTH, height: HEIGHT, frames: FRAMES,
            seconds: (Date.now() - started) / 1000, load: { start: loadAtStart, end: loadavg()[0], cores: cpus().length, steal: stealShare(timesAtStart, cpuTimes()) }, rows, far, inside, widgets, threads, governor, hitDepth, companions, headlineSteps: HEADLINE_STEPS,
        };
        writeFileSync(join(root, 'bench/REPORT.md'), writeReport(results));
        writeFileSync(join(root, 'bench/error-vs-time.svg'), errorVersusTimePlot(rows, HEADLINE_STEPS));
        log('wrote bench/REPORT.md and bench/error-vs-time.svg');
    } finally {
        await browser.close();
    }
}
