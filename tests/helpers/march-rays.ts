// Drives tests/pages/march-rays.html from Node: rays are loaded once, and each march comes back
// as float32 bytes, so a frame of 76 800 rays crosses in a fraction of a second.
import type { Page } from 'playwright-core';
import type { Defines } from '../../lib/glsl/compose.ts';
import type { UniformValue } from '../../lib/gl/program.ts';
import type { MarchRaysResult } from '../pages/march-rays.ts';

export type MarchedRays = { t: Float32Array; steps: number[]; status: number[]; frameMs: number[]; compileMs: number };

const toBase64 = (values: number[]) => Buffer.from(new Float32Array(values).buffer).toString('base64');

/** Loads width × height rays (xyz each, rows bottom-up) into the page's textures. */
export async function loadRays(page: Page, width: number, height: number, origins: number[], directions: number[]): Promise<void> {
    await page.evaluate((r) => window.loadRays(r), { width, height, origins: toBase64(origins), directions: toBase64(directions) });
}

/** Marches the loaded rays with these defines and uniforms; `frames` more are timed. */
export async function marchRays(page: Page, defines: Defines, uniforms: Record<string, UniformValue>, frames = 0): Promise<MarchedRays> {
    const result: MarchRaysResult = await page.evaluate((r) => window.marchRays(r), { defines, uniforms, frames });
    const bytes = Buffer.from(result.data, 'base64');
    const packed = new Float32Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 4);
    const count = packed.length / 2;
    const codes = Array.from(packed.subarray(count));
    return {
        t: packed.subarray(0, count), steps: codes.map((c) => Math.floor(c / 4)), status: codes.map((c) => c % 4),
        frameMs: result.frameMs, compileMs: result.compileMs,
    };
}
