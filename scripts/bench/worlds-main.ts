// The entry of node scripts/bench-worlds.mjs: opens Level 5's page on llvmpipe, measures both
// figures (./worlds.ts) and writes bench/WORLDS.md.
import { writeFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { join } from 'node:path';
import { closeSite, openWidgetPage } from '../../tests/helpers/browser.ts';
import { measureFractals, measureReflections, writeWorldsReport } from './worlds.ts';

export async function runWorldsBench(root: string): Promise<void> {
    const started = Date.now();
    const log = (line: string) => console.log(`${((Date.now() - started) / 1000).toFixed(0).padStart(4)} s ${line}`);
    const session = await openWidgetPage('llvmpipe', 'levels/5-worlds.html');
    try {
        const renderer = await session.page.evaluate(() => {
            const gl = document.createElement('canvas').getContext('webgl2')!;
            return String(gl.getParameter(gl.getExtension('WEBGL_debug_renderer_info')!.UNMASKED_RENDERER_WEBGL));
        });
        const reflections = await measureReflections(session.page, log);
        const fractals = await measureFractals(session.page, log);
        if (session.problems.console.length > 0) throw new Error(`the page logged: ${session.problems.console.join('; ')}`);
        const date = new Date().toISOString().slice(0, 16).replace('T', ' ') + ' UTC';
        writeFileSync(join(root, 'bench/WORLDS.md'), writeWorldsReport({ date, renderer, load: loadavg()[0], reflections, fractals }));
        log('wrote bench/WORLDS.md');
    } finally {
        await closeSite(session);
    }
}
