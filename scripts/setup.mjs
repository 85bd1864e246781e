// Installs what a fresh clone is missing: npm packages from the lock file and, with --browser,
// Debian's chromium and glslang-tools (through apt-get when running as root).
import { execFileSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const SYSTEM_TOOLS = [
    { command: '/usr/bin/chromium', pkg: 'chromium' },
    { command: '/usr/bin/glslangValidator', pkg: 'glslang-tools' },
    { command: '/usr/bin/pdftotext', pkg: 'poppler-utils' },
];

function run(command, args) {
    execFileSync(command, args, { cwd: root, stdio: 'inherit', env: { ...process.env, DEBIAN_FRONTEND: 'noninteractive' } });
}

// node_modules remembers which lock file it was installed from; a changed lock file reinstalls.
const lockHash = createHash('sha256').update(readFileSync(join(root, 'package-lock.json'))).digest('hex');
const stamp = join(root, 'node_modules/.installed-from-lock');
if (!existsSync(stamp) || readFileSync(stamp, 'utf8') !== lockHash) {
    console.log('setup: installing npm packages from package-lock.json');
    run('npm', ['ci', '--no-audit', '--no-fund']);
    writeFileSync(stamp, lockHash);
}

if (process.argv.includes('--browser')) {
    const missing = SYSTEM_TOOLS.filter((tool) => !existsSync(tool.command)).map((tool) => tool.pkg);
    if (missing.length > 0) {
        if (process.getuid?.() !== 0) {
            console.error(`setup: the tests need Debian's ${missing.join(' and ')}: run  sudo apt-get install -y ${missing.join(' ')}`);
            process.exit(1);
        }
        console.log(`setup: installing ${missing.join(', ')} with apt-get`);
        run('apt-get', ['update', '-qq']);
        run('apt-get', ['install', '-y', '-qq', '--no-install-recommends', ...missing, 'fonts-dejavu-core']);
    }
}
