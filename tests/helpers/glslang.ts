// glslangValidator on one shader source: a CPU-only compile check, with the log when it fails.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const work = mkdtempSync(join(tmpdir(), 'glslang-'));

export function validate(source: string, stage: 'frag' | 'vert'): { ok: boolean; log: string } {
    const file = join(work, `shader.${stage}`);
    writeFileSync(file, source);
    try {
        execFileSync('glslangValidator', [file], { encoding: 'utf8' });
        return { ok: true, log: '' };
    } catch (error) {
        return { ok: false, log: String((error as { stdout?: string }).stdout ?? error) };
    }
}
