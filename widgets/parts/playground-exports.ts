// The playground's exports: the program as one Shadertoy shader (downloaded, and shown in a text box
// to copy), and the field's surface as a binary STL for 3D printing, sampled on the GPU at the
// reader's grid with a progress bar, meshed in a worker when the grid is large, and scaled so that its
// longest side is the length in millimetres the reader asks for.
import type { FieldGrid } from '../../lib/playground/marching-cubes.ts';
import { exportStl } from '../../lib/playground/stl-export.ts';
import { PRINT_SIDE, sizeWords } from '../../lib/playground/stl-print.ts';
import { exportShadertoy } from '../../lib/playground/shadertoy.ts';
import { PLAYGROUND } from '../../lib/playground/schema.ts';
import type { Stage } from '../../lib/render/stages.ts';
import type { Orbit } from '../../lib/scenes/fractals.ts';
import { element } from './figure.ts';
import { type GridSampler, sampleGrid } from './playground-grid.ts';

export type Exportable = {
    shadertoy(): { ok: true; code: string } | { ok: false; message: string };
    /** The field at the nodes of an n³ grid, sampled on the GPU; `progress` hears the share done. */
    sampleGrid(n: number, progress: (share: number) => void): Promise<FieldGrid>;
    grids: readonly number[];
    workerUrl: URL;
    /** The grid spans the cube [−extent, extent]³. */
    extent: number;
};

type Exporter = GridSampler & { running: { source: string }; sliders: { uniforms: Record<string, number> }; state: Orbit; renderView: { stages: ReadonlySet<Stage> } };

/** What the playground exports: the program drawn now, at the sliders and the camera as they are. */
export function playgroundExports(widget: Exporter, workerUrl: URL): Exportable {
    return {
        shadertoy: () => exportShadertoy(widget.running.source, { stages: widget.renderView.stages, sliders: widget.sliders.uniforms, orbit: widget.state }),
        sampleGrid: (n, progress) => sampleGrid(widget, n, progress),
        grids: PLAYGROUND.stlGrids,
        extent: PLAYGROUND.stlExtent,
        workerUrl,
    };
}

function download(data: BlobPart, type: string, name: string): void {
    const link = element('a');
    link.href = URL.createObjectURL(new Blob([data], { type }));
    link.download = name;
    link.click();
    setTimeout(() => URL.revokeObjectURL(link.href), 1000);
}

function button(text: string, title: string): HTMLButtonElement {
    const node = element('button', 'action-button', text);
    node.type = 'button';
    node.title = title;
    return node;
}

export function mountExports(row: HTMLElement, after: HTMLElement, source: Exportable): void {
    const panel = element('div', 'playground-export');
    panel.hidden = true;
    const status = element('p', 'playground-export-status');
    status.setAttribute('aria-live', 'polite');
    const code = element('textarea', 'playground-export-code');
    Object.assign(code, { readOnly: true, spellcheck: false, wrap: 'off', hidden: true });
    code.setAttribute('aria-label', 'The Shadertoy shader, to copy');
    const bar = element('progress', 'playground-export-progress');
    bar.max = 1;
    bar.hidden = true;
    bar.setAttribute('aria-label', 'STL export progress');
    panel.append(status, bar, code);
    after.after(panel);

    const shadertoy = button('Export for Shadertoy', 'Download the program as one Shadertoy shader, and show it to copy');
    shadertoy.addEventListener('click', () => {
        panel.hidden = false;
        const made = source.shadertoy();
        bar.hidden = true;
        code.hidden = !made.ok;
        if (!made.ok) {
            status.textContent = `The export needs code that links: ${made.message}`;
            return;
        }
        code.value = made.code;
        status.textContent = 'Downloaded as playground-shadertoy.glsl; the same text is below. Paste it into a new shader on shadertoy.com.';
        download(made.code, 'text/plain', 'playground-shadertoy.glsl');
    });

    const grid = element('select', 'playground-export-grid');
    grid.setAttribute('aria-label', 'STL grid size');
    for (const n of source.grids) grid.append(Object.assign(element('option', '', `${n}³`), { value: String(n) }));
    grid.value = String(source.grids[2] ?? source.grids[0]);
    const side = element('input', 'playground-export-side');
    Object.assign(side, { type: 'number', min: String(PRINT_SIDE.min), max: String(PRINT_SIDE.max), step: '1', value: String(PRINT_SIDE.default) });
    side.setAttribute('aria-label', 'STL longest side in millimetres');
    side.title = 'The printed model’s longest side, in millimetres';
    const sideLabel = element('label', 'playground-export-side-label', 'longest side ');
    sideLabel.append(side, ' mm');
    const stl = button('Export STL', 'Sample the field on a grid and download its surface as an STL file for 3D printing');
    stl.addEventListener('click', async () => {
        const n = Number(grid.value);
        const mm = Math.min(PRINT_SIDE.max, Math.max(PRINT_SIDE.min, Number(side.value) || PRINT_SIDE.default));
        side.value = String(mm);
        panel.hidden = false;
        code.hidden = true;
        bar.hidden = false;
        bar.value = 0;
        stl.disabled = true;
        status.textContent = `Sampling the field on ${n}³ points on the GPU…`;
        try {
            const sampled = await source.sampleGrid(n, (share) => (bar.value = share));
            status.textContent = `Meshing the ${n}³ grid by marching cubes…`;
            const { stl: file, size } = await exportStl(sampled, mm, source.workerUrl);
            const triangles = (file.byteLength - 84) / 50;
            download(file, 'model/stl', 'playground.stl');
            status.textContent = triangles > 0
                ? `Downloaded playground.stl: ${sizeWords(size)}, ${triangles.toLocaleString('en')} triangles from a ${n}³ grid over the cube from −${source.extent} to ${source.extent}.`
                : `The surface does not cross the cube from −${source.extent} to ${source.extent} that the export samples: nothing to mesh.`;
        } catch (error) {
            status.textContent = `The STL export failed: ${error instanceof Error ? error.message : String(error)}`;
        } finally {
            bar.hidden = true;
            stl.disabled = false;
        }
    });
    row.append(shadertoy, grid, sideLabel, stl);
}
