// The benchmark files beside bench/REPORT.md: npm run bench writes each of them too, and each can
// be written alone by its own script. The pages quote their numbers from these files, so they stay
// files of their own; REPORT.md links to each (companionSection).
import { writeFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Browser } from 'playwright-core';
import { measureLight, lightSection } from './light.ts';
import { runNormalsBench } from './normals.ts';
import { runWorldsBench } from './worlds-main.ts';
import { glyphSection, measureGlyphs } from './glyph.ts';
import { stlReport } from './stl.ts';

/** error: what stopped a companion that failed (the others still run, and the report says so). */
export type CompanionRun = { file: string; what: string; alone: string; seconds: number; error: string | null };

/** Level 4's light measurements on the test page, written to bench/LIGHT.md. */
export async function writeLightReport(root: string, browser: Browser, pagesUrl: string, log: (line: string) => void): Promise<void> {
    const page = await browser.newPage();
    await page.goto(pagesUrl + 'light-bench.html');
    const renderer = await page.evaluate(() => window.renderer());
    if (!/llvmpipe/.test(renderer)) throw new Error(`the benchmark runs on llvmpipe, not on ${renderer}`);
    await page.close();
    writeFileSync(join(root, 'bench/LIGHT.md'), lightSection(await measureLight(browser, pagesUrl, log), renderer));
}

/** Runs every companion benchmark in turn (the site built and served for the worlds, the test pages at pagesUrl). */
export async function runCompanions(root: string, browser: Browser, pagesUrl: string, log: (line: string) => void): Promise<CompanionRun[]> {
    const runs: CompanionRun[] = [];
    const timed = async (file: string, what: string, alone: string, work: () => Promise<void> | void) => {
        log(`bench/${file}`);
        const started = Date.now();
        let error: string | null = null;
        try {
            await work();
        } catch (failure) {
            error = failure instanceof Error ? failure.message : String(failure);
            log(`bench/${file} failed: ${error}`);
        }
        runs.push({ file, what, alone, seconds: (Date.now() - started) / 1000, error });
    };
    await timed('LIGHT.md', 'Level 4: soft shadows against an area light by step count, the renderer\'s evaluations and ms by stage',
        'node scripts/bench/light-main.mjs', () => writeLightReport(root, browser, pagesUrl, log));
    await timed('NORMALS.md', 'Level 4: the normal estimators\' angular error by h, on the GPU in float32 and in the twin (with `normals.svg`)',
        'node scripts/bench-normals.mjs', () => runNormalsBench(root, pagesUrl));
    await timed('WORLDS.md', 'Level 5: reflections by bounce, the fractals with and without their bounding volumes, misses against a reference march',
        'node scripts/bench-worlds.mjs', () => runWorldsBench(root));
    await timed('GLYPH.md', 'Level 5: the glyph\'s edge error, bitmap against distance texture, by size and magnification (Node only)',
        'node scripts/bench-glyph.mjs', () => writeFileSync(join(root, 'bench/GLYPH.md'), glyphSection(measureGlyphs())));
    await timed('STL.md', 'the playground\'s STL export: marching cubes and the STL writer by grid size (Node only)',
        'node scripts/bench-stl.mjs', () => writeFileSync(join(root, 'bench/STL.md'), stlReport()));
    return runs;
}

export function companionSection(runs: CompanionRun[]): string {
    const rows = runs.map((r) => `| [\`bench/${r.file}\`](${r.file}) | ${r.what} | \`${r.alone}\` | ${r.error === null ? `${Math.round(r.seconds)} s` : `**failed**, the file is not this run's: ${r.error.split('\n')[0].replace(/\|/g, '\\|')}`} |`);
    return `Written in this same run, after the rows above, each also alone by its own script; the pages quote them by file.

| file | what it measures | alone | took |
| --- | --- | --- | ---: |
${rows.join('\n')}`;
}
