// The built site as files: every page carries a strict Content-Security-Policy and a favicon, holds
// no inline script, handler or style, and every internal link and fragment resolves.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join, normalize } from 'node:path';
import { DIST, PAGES } from '../helpers/pages.ts';
const html = (page: string) => readFileSync(join(DIST, page), 'utf8');
const ids = (text: string) => new Set([...text.matchAll(/\sid="([^"]+)"/g)].map((m) => m[1]));

describe('the built site', () => {
    for (const page of PAGES) {
        test(`${page}: a CSP whose script policy allows no inline or eval`, () => {
            const csp = /<meta http-equiv="Content-Security-Policy" content="([^"]+)"/.exec(html(page))?.[1];
            assert.ok(csp, 'no CSP meta tag');
            const script = /script-src ([^;]+)/.exec(csp)?.[1] ?? /default-src ([^;]+)/.exec(csp)?.[1] ?? '';
            assert.equal(script.trim(), "'self'");
            assert.doesNotMatch(csp, /unsafe-inline|unsafe-eval/);
        });

        test(`${page}: no inline scripts, handlers or style attributes`, () => {
            const text = html(page);
            assert.deepEqual([...text.matchAll(/<script(?![^>]*\ssrc=)[^>]*>/g)].map((m) => m[0]), []);
            assert.deepEqual([...text.matchAll(/\son[a-z]+\s*=/gi)].map((m) => m[0]), []);
            assert.deepEqual([...text.matchAll(/\sstyle\s*=/gi)].map((m) => m[0]), []);
            assert.doesNotMatch(text, /<style[\s>]/);
        });

        test(`${page}: a favicon, and every internal link, fragment and asset resolves`, () => {
            const text = html(page);
            assert.match(text, /<link rel="icon" href="[^"]+"/);
            const references = [...text.matchAll(/\s(?:href|src)="([^"]+)"/g)].map((m) => m[1]);
            assert.ok(references.length > 3);
            for (const reference of references) {
                assert.doesNotMatch(reference, /^(https?:)?\/\//, `${reference} leaves the site`);
                assert.doesNotMatch(reference, /^\//, `${reference} is not relative`);
                const [path, fragment] = reference.split('#');
                const target = path ? normalize(join(dirname(join(DIST, page)), path)) : join(DIST, page);
                assert.ok(existsSync(target), `${reference} does not exist`);
                if (fragment) assert.ok(ids(readFileSync(target, 'utf8')).has(fragment), `${reference}: no element with id "${fragment}"`);
            }
        });
    }
});
