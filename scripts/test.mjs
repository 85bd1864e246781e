// npm test: builds the site, type-checks, bundles every tests/**/*.test.ts for Node and runs them
// with node's test runner, then prints the time each file took. --update-goldens rewrites the golden images instead of comparing.
import { build } from 'esbuild';
import { spawnSync } from 'node:child_process';
import { readdirSync, rmSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';
import { buildSite } from './build.mjs';
import { shaderPlugin } from './shader-plugin.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const out = join(root, '.build/tests');

function findTests(dir) {
    return readdirSync(dir, { withFileTypes: true }).flatMap((entry) => {
        const path = join(dir, entry.name);
        if (entry.isDirectory()) return findTests(path);
        return entry.name.endsWith('.test.ts') ? [path] : [];
    });
}

await buildSite({ quiet: true });
const typecheck = spawnSync(join(root, 'node_modules/.bin/tsc'), ['--noEmit', '-p', root], { stdio: 'inherit' });
if (typecheck.status !== 0) {
    console.error('test: the type check failed (above); no tests were run');
    process.exit(1);
}

const filter = process.argv.slice(2).filter((arg) => !arg.startsWith('--'));
// Matched against the path inside tests/, so the checkout's own folder name never matches.
const tests = findTests(join(root, 'tests')).filter((file) => filter.length === 0 || filter.some((f) => relative(join(root, 'tests'), file).includes(f)));
rmSync(out, { recursive: true, force: true });
await build({
    entryPoints: tests,
    outdir: out,
    outbase: join(root, 'tests'),
    outExtension: { '.js': '.mjs' },
    bundle: true,
    platform: 'node',
    format: 'esm',
    target: 'node20',
    packages: 'external',
    sourcemap: 'inline',
    plugins: [shaderPlugin(root)],
    logLevel: 'error',
});

const files = tests.map((file) => join(out, relative(join(root, 'tests'), file)).replace(/\.ts$/, '.mjs'));
const env = { ...process.env, SIGNED_DISTANCE_ROOT: root };
if (process.argv.includes('--update-goldens')) env.UPDATE_GOLDENS = '1';
// Browser tests share two cores: one file at a time keeps each one's timing honest.
const reporters = ['--test-reporter=spec', '--test-reporter-destination=stdout', `--test-reporter=${join(root, 'scripts/test-times.mjs')}`, '--test-reporter-destination=stdout'];
const result = spawnSync(process.execPath, ['--enable-source-maps', '--test', '--test-concurrency=1', ...reporters, ...files], { stdio: 'inherit', env, cwd: root });
process.exit(result.status ?? 1);
