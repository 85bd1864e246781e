// The built pages, and the widgets on each, for tests that walk the whole site.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { ROOT } from './root.ts';
// @ts-expect-error: a plain JavaScript module of the project's scripts.
import { readSiteMap, sitePages } from '../../scripts/site-frame.mjs';

export const DIST = join(ROOT, 'dist');

/** The landing page and every written level of the site map (site/levels.json), as the build writes them. */
export const PAGES: string[] = sitePages(readSiteMap(ROOT));

/** The data-widget names on a page, in document order. */
export function widgetsOn(page: string): string[] {
    return [...readFileSync(join(DIST, page), 'utf8').matchAll(/data-widget="([a-z0-9-]+)"/g)].map((m) => m[1]);
}
