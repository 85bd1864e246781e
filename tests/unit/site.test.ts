// The built site as files: every page carries a strict Content-Security-Policy and a favicon, holds
// no inline script, handler or style, and every internal link and fragment resolves.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join, normalize } from 'node:path';
import { DIST, LEVELS, PAGES } from '../helpers/pages.ts';
const html = (page: string) => readFileSync(join(DIST, page), 'utf8');
const ids = (text: string) => new Set([...text.matchAll(/\sid="([^"]+)"/g)].map((m) => m[1]));

describe('the built site', () => {
    test('the course list, each level\'s title and its level links follow the site map', () => {
        const listed = [...html('index.html').matchAll(/<li(?: class="coming")?>.*?<strong>([^<]+)<\/strong>/g)].map((m) => m[1]);
        assert.deepEqual(listed, LEVELS.map((level) => level.title));
        for (const level of LEVELS.filter((entry) => entry.written)) {
            const text = html(level.path);
            assert.ok(text.includes(`<h1>${level.title}</h1>`), `${level.path}: no <h1>${level.title}</h1>`);
            // A level's own link by rel, or the number of a next level still being written.
            const link = (rel: string) => new RegExp(`<nav aria-label="Levels">.*?(?:<a href="([^"]+)" rel="${rel}">|<span><span class="nav-long">Level (\\d+) \\(being written\\))`).exec(text)?.slice(1).find(Boolean);
            const before = LEVELS.find((entry) => entry.number === level.number - 1);
            const after = LEVELS.find((entry) => entry.number === level.number + 1);
            assert.equal(link('prev'), before ? before.path.replace('levels/', '') : '../index.html', `${level.path}: previous`);
            assert.equal(link('next'), !after ? '../index.html' : after.written ? after.path.replace('levels/', '') : String(after.number), `${level.path}: next`);
        }
    });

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
