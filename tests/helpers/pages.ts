// The built pages, and the widgets on each, for tests that walk the whole site.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { ROOT } from './root.ts';
// @ts-expect-error: a plain JavaScript module of the project's scripts.
import { readSiteMap, sitePages } from '../../scripts/site-frame.mjs';

export const DIST = join(ROOT, 'dist');

export type Level = { number: number; path: string; title: string; difficulty: number; prerequisites: number[]; promise: string; written: boolean };

/** The site map, site/levels.json. */
export const LEVELS: Level[] = readSiteMap(ROOT);

/** The landing page and every written level, as the build writes them. */
export const PAGES: string[] = sitePages(LEVELS);

/** The data-widget names on a page, in document order. */
export function widgetsOn(page: string): string[] {
    return [...readFileSync(join(DIST, page), 'utf8').matchAll(/data-widget="([a-z0-9-]+)"/g)].map((m) => m[1]);
}
