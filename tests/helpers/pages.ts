// The built pages, and the widgets on each, for tests that walk the whole site.
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { ROOT } from './browser.ts';

export const DIST = join(ROOT, 'dist');

export const PAGES: string[] = [
    'index.html',
    ...readdirSync(join(DIST, 'levels')).filter((f) => f.endsWith('.html')).sort().map((f) => `levels/${f}`),
];

/** The data-widget names on a page, in document order. */
export function widgetsOn(page: string): string[] {
    return [...readFileSync(join(DIST, page), 'utf8').matchAll(/data-widget="([a-z0-9-]+)"/g)].map((m) => m[1]);
}
