import { launch } from '../../tests/helpers/browser.ts';
import { measureWidgets } from './widgets.ts';
export async function run(siteUrl: string, pages: string[], only: string[]) {
    const browser = await launch('llvmpipe');
    const rows = await measureWidgets(browser, siteUrl, pages, (l) => { if (only.length === 0 || only.some((w) => l.includes(w + ':'))) console.log(l); });
    for (const r of rows) if (only.length === 0 || only.includes(r.widget)) console.log(`${r.widget.padEnd(18)} in ${r.inputMs.toFixed(2)} forced ${r.forcedMs.toFixed(2)} bare ${r.bareMs.toFixed(2)} ratio ${r.ratio.median.toFixed(2)} (${r.ratio.low.toFixed(2)}-${r.ratio.high.toFixed(2)}) handler ${r.handlerMs.toFixed(2)} beforeDraw ${r.beforeDrawMs.toFixed(2)} layout ${((r as any).readoutLayoutMs ?? (r as any).forcedLayoutMs).toFixed(2)} alloc ${(r.bytesPerFrame/1024).toFixed(1)}K`);
    await browser.close();
}
