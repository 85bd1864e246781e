// Golden-image comparison with an explicit per-channel tolerance. On a mismatch it writes the
// actual, expected and diff images to tests/output/; UPDATE_GOLDENS=1 rewrites the golden instead.
import { PNG } from 'pngjs';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { ROOT } from './root.ts';

export type Rgba = { width: number; height: number; data: Uint8Array };

/** How far a pixel may be off: each channel within `channel` (0–255), except on `outlierShare` of the pixels. */
export type Tolerance = { channel: number; outlierShare: number };

export const GOLDEN_DIR = join(ROOT, 'tests/goldens');
const OUTPUT_DIR = join(ROOT, 'tests/output');

/** readPixels rows run bottom-up; PNG rows run top-down. */
export function flipRows(image: Rgba): Rgba {
    const row = image.width * 4;
    const data = new Uint8Array(image.data.length);
    for (let y = 0; y < image.height; y++) data.set(image.data.subarray(y * row, (y + 1) * row), (image.height - 1 - y) * row);
    return { ...image, data };
}

export function writePng(path: string, image: Rgba): void {
    const png = new PNG({ width: image.width, height: image.height });
    png.data = Buffer.from(image.data);
    writeFileSync(path, PNG.sync.write(png));
}

export function readPng(path: string): Rgba {
    const png = PNG.sync.read(readFileSync(path));
    return { width: png.width, height: png.height, data: new Uint8Array(png.data) };
}

export type Comparison = { ok: boolean; outliers: number; worst: number; message: string };

export function compareImages(actual: Rgba, expected: Rgba, tolerance: Tolerance): Comparison & { diff: Rgba } {
    if (actual.width !== expected.width || actual.height !== expected.height) {
        const message = `size ${actual.width}×${actual.height}, golden ${expected.width}×${expected.height}`;
        return { ok: false, outliers: Infinity, worst: Infinity, message, diff: actual };
    }
    const diff = new Uint8Array(actual.data.length);
    let outliers = 0;
    let worst = 0;
    for (let i = 0; i < actual.data.length; i += 4) {
        let pixelWorst = 0;
        for (let c = 0; c < 3; c++) pixelWorst = Math.max(pixelWorst, Math.abs(actual.data[i + c] - expected.data[i + c]));
        worst = Math.max(worst, pixelWorst);
        const bad = pixelWorst > tolerance.channel;
        if (bad) outliers++;
        diff.set(bad ? [255, 40, 40, 255] : [expected.data[i] >> 2, expected.data[i + 1] >> 2, expected.data[i + 2] >> 2, 255], i);
    }
    const pixels = actual.width * actual.height;
    const ok = outliers <= tolerance.outlierShare * pixels;
    const message = `${outliers} of ${pixels} pixels (${((100 * outliers) / pixels).toFixed(3)} %) differ by more than ${tolerance.channel}/255 ` +
        `(allowed ${(100 * tolerance.outlierShare).toFixed(3)} %); worst channel difference ${worst}`;
    return { ok, outliers, worst, message, diff: { width: actual.width, height: actual.height, data: diff } };
}

/** Compares against tests/goldens/<name>.png, or writes it when UPDATE_GOLDENS=1 (llvmpipe only). */
export function checkGolden(name: string, actual: Rgba, tolerance: Tolerance, { canUpdate }: { canUpdate: boolean }): Comparison {
    const goldenPath = join(GOLDEN_DIR, `${name}.png`);
    if (process.env.UPDATE_GOLDENS === '1' && canUpdate) {
        mkdirSync(GOLDEN_DIR, { recursive: true });
        writePng(goldenPath, actual);
        return { ok: true, outliers: 0, worst: 0, message: `wrote ${goldenPath}` };
    }
    if (!existsSync(goldenPath)) {
        return { ok: false, outliers: Infinity, worst: Infinity, message: `no golden ${goldenPath}: run npm run update-goldens` };
    }
    const result = compareImages(actual, readPng(goldenPath), tolerance);
    if (!result.ok) {
        mkdirSync(OUTPUT_DIR, { recursive: true });
        const stem = join(OUTPUT_DIR, name);
        writePng(`${stem}.actual.png`, actual);
        writePng(`${stem}.expected.png`, readPng(goldenPath));
        writePng(`${stem}.diff.png`, result.diff);
        result.message += `; wrote ${stem}.{actual,expected,diff}.png`;
    }
    return result;
}

/** The tolerances: llvmpipe is the reference and deterministic; SwiftShader differs a little in smooth shading. */
export const TOLERANCE: Record<'llvmpipe' | 'swiftshader', Tolerance> = {
    llvmpipe: { channel: 2, outlierShare: 0.0005 },
    swiftshader: { channel: 6, outlierShare: 0.01 },
};

/** Whether pixel i (an index into the pixels, not the bytes) of two images of one size differs by more than `threshold` (of 255) in any of R, G, B. */
export function pixelChanged(a: Rgba, b: Rgba, i: number, threshold: number): boolean {
    return [0, 1, 2].some((c) => Math.abs(a.data[i * 4 + c] - b.data[i * 4 + c]) > threshold);
}
