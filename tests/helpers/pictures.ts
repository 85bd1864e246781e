// How many colours a figure's picture holds, counted in the page: a blank or cleared canvas has
// one, a drawn figure many. Used where a test only needs to know that something was drawn.
import type { Page } from 'playwright-core';

/** For each widget figure in document order: its name, state and the distinct colours of its snapshot. */
export async function snapshotColours(page: Page): Promise<{ name: string; state: string; colours: number }[]> {
    return page.evaluate(() => [...document.querySelectorAll<HTMLElement>('figure[data-widget]')].map((figure) => {
        let colours = 0;
        window.signedDistance.widgets.get(figure)?.snapshot((canvas) => {
            const copy = document.createElement('canvas');
            copy.width = canvas.width;
            copy.height = canvas.height;
            const context = copy.getContext('2d')!;
            context.drawImage(canvas, 0, 0);
            const data = context.getImageData(0, 0, copy.width, copy.height).data;
            const seen = new Set<number>();
            for (let i = 0; i < data.length; i += 4 * 3) seen.add((data[i] << 16) | (data[i + 1] << 8) | data[i + 2]);
            colours = seen.size;
        });
        return { name: figure.dataset.widget ?? '', state: figure.dataset.state ?? '', colours };
    }));
}
