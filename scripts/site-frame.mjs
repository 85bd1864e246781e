// Wraps each source page in what every page shares, from the one site map (site/levels.json): the
// head with its CSP, the header with the level links, a level's badge, title and next-level card,
// and the landing page's course list. A source page is its <title>, its description and its <main>.
import { readFileSync } from 'node:fs';
import { dirname, join, posix } from 'node:path';

const CSP = "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data: blob:; connect-src 'self'; object-src 'none'; base-uri 'none'; form-action 'none'";
const LANDING = 'index.html';

export function readSiteMap(root) {
    return JSON.parse(readFileSync(join(root, 'site/levels.json'), 'utf8'));
}

/** The pages the build writes: the landing page and every written level. */
export function sitePages(levels) {
    return [LANDING, ...levels.filter((level) => level.written).map((level) => level.path)];
}

export function framePage(source, page, levels) {
    const parts = /^\s*(<title>[^<]+<\/title>)\s*(<meta name="description" content="[^"]+">)\s*<main>\n([\s\S]*)<\/main>\s*$/.exec(source);
    if (!parts) throw new Error(`${page}: a source page is its <title>, its <meta name="description"> and its <main>, nothing else`);
    const [, title, description, body] = parts;
    const url = (target) => posix.relative(dirname(page), target);
    const level = levels.find((entry) => entry.path === page);
    if (page !== LANDING && !level?.written) throw new Error(`${page}: not a written level of site/levels.json`);
    if (level) checkPrerequisites(body, page, level, levels);
    const main = page === LANDING ? body.replace('<ol class="course-map"></ol>', courseList(levels, url)) : levelMain(body, level, levels, url);
    return `<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<meta http-equiv="Content-Security-Policy" content="${CSP}">
${title}
${description}
<link rel="icon" href="${url('images/favicon.svg')}" type="image/svg+xml">
<link rel="stylesheet" href="${url('styles/site.css')}">
<script type="module" src="${url('assets/main.js')}"></script>
</head>
<body${page === LANDING ? ' class="landing"' : ''}>
<header class="site-header">
  <a class="wordmark" href="${url(LANDING)}"><span class="diamond" aria-hidden="true">◆</span> Signed Distance</a>
${level ? `  ${levelNav(level, levels, url)}\n` : ''}</header>
<main>
${main}</main>
</body>
</html>
`;
}

function dots(difficulty) {
    return `<span class="dots" role="img" aria-label="difficulty ${difficulty} of 3">${'●'.repeat(difficulty)}${'○'.repeat(3 - difficulty)}</span>`;
}

const badge = (level) => `Level ${level.number} ${dots(level.difficulty)}`;

function levelMain(body, level, levels, url) {
    const next = levels.find((entry) => entry.number === level.number + 1);
    const card = !next ? ''
        : next.written ? `<a class="next-level" href="${url(next.path)}"><span>Level ${next.number}</span><strong>${next.title}</strong></a>\n`
        : `<div class="next-level next-level-coming"><span>Next · Level ${next.number} · being written</span><strong>${next.title}</strong></div>\n`;
    return `<p class="badge">${badge(level)}</p>\n<h1>${level.title}</h1>\n${body}${card}`;
}

// On a phone only the short form shows ("← 2 · 4 →"); the long one stays the link's accessible name.
const label = (long, short) => `<span class="nav-long">${long}</span><span class="nav-short" aria-hidden="true">${short}</span>`;

function levelNav(level, levels, url) {
    const previous = levels.find((entry) => entry.number === level.number - 1);
    const next = levels.find((entry) => entry.number === level.number + 1);
    const back = previous
        ? `<a href="${url(previous.path)}" rel="prev">← ${label(`Level ${previous.number}`, previous.number)}</a>`
        : `<a href="${url(LANDING)}" rel="prev">← ${label('Course map', 'Map')}</a>`;
    const forward = !next ? `<a href="${url(LANDING)}" rel="next">${label('Course map', 'Map')} →</a>`
        : next.written ? `<a href="${url(next.path)}" rel="next">${label(`Level ${next.number}`, next.number)} →</a>`
        : `<span>${label(`Level ${next.number} (being written)`, `${next.number} soon`)}</span>`;
    return `<nav aria-label="Levels">${back}<span class="nav-dot" aria-hidden="true">·</span>${forward}</nav>`;
}

function courseList(levels, url) {
    const items = levels.map((level) => {
        const heading = `<span class="badge">${badge(level)}</span><strong>${level.title}</strong>`;
        return level.written
            ? `<li><a href="${url(level.path)}">${heading}</a><p>${level.promise}</p></li>`
            : `<li class="coming"><div>${heading}</div><p>${level.promise}</p><p class="coming-note">Being written</p></li>`;
    });
    return `<ol class="course-map">\n${items.join('\n')}\n</ol>`;
}

// The prerequisites line links to exactly the levels the site map names.
function checkPrerequisites(body, page, level, levels) {
    const line = /<p class="prerequisites">([\s\S]*?)<\/p>/.exec(body)?.[1] ?? '';
    const linked = [...line.matchAll(/href="([^"]+)"/g)].map((m) => m[1]).sort();
    const named = level.prerequisites.map((number) => posix.relative(dirname(page), levels.find((entry) => entry.number === number).path)).sort();
    if (linked.join() !== named.join()) throw new Error(`${page}: the prerequisites line links to [${linked}], site/levels.json names [${named}]`);
}
