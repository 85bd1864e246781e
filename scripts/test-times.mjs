// A reporter for node's test runner, beside spec: at the end of the run, how long each test file
// took (its whole process: browser launch, page loads and tests), slowest first, with its tests.
import { relative } from 'node:path';

export default async function* testTimes(source) {
    const files = new Map();
    // Files run one at a time; a test's own location may be a helper's (source-mapped), so each
    // test counts for the file that is running.
    let running;
    for await (const { type, data } of source) {
        const isFile = data?.file !== undefined && data.name === data.file;
        if (isFile && type === 'test:dequeue') {
            running = { seconds: 0, tests: 0, failed: 0 };
            files.set(data.file, running);
        } else if (isFile && type === 'test:complete') {
            files.get(data.file).seconds = data.details.duration_ms / 1000;
        } else if (running && !isFile && (type === 'test:pass' || type === 'test:fail') && data.details?.type !== 'suite') {
            running.tests++;
            if (type === 'test:fail') running.failed++;
        }
    }
    const rows = [...files].sort(([, a], [, b]) => b.seconds - a.seconds);
    const total = rows.reduce((sum, [, file]) => sum + file.seconds, 0);
    const root = process.env.SIGNED_DISTANCE_ROOT ?? process.cwd();
    yield `\ntime by test file (${rows.length} files, ${total.toFixed(0)} s in all)\n`;
    for (const [path, file] of rows) {
        const name = relative(root, path).replace(/^\.build\//, '').replace(/\.mjs$/, '.ts');
        yield `${file.seconds.toFixed(1).padStart(8)} s ${String(file.tests).padStart(5)} tests${file.failed ? ` (${file.failed} failed)` : ''}  ${name}\n`;
    }
}
