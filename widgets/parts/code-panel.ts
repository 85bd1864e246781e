// The code panel: one click shows the composed fragment shader a widget runs, file by file with
// headers and each file's own line numbers, the knob defines as currently set, and a copy button
// that copies the exact source string handed to the driver. A widget that draws with a second
// program (the look-at camera's outside view) lists its stages after, file by file as well.
import type { Defines } from '../../lib/glsl/compose.ts';
import { defineLines } from '../../lib/glsl/compose.ts';
import { type LinkedShader, shaderPath } from '../../lib/glsl/link.ts';
import { element } from './figure.ts';
import { highlightLine } from './highlight.ts';

export class CodePanel {
    private readonly body = element('div', 'code-body');
    private readonly copyButton = element('button', 'code-copy', 'Copy source');
    private readonly summaryNote = element('span', 'code-summary-note');
    private shown: { scene: LinkedShader; defines: Defines; source: string } | null = null;
    private readonly others: { name: string; stages: readonly LinkedShader[] }[] = [];

    constructor(private readonly details: HTMLDetailsElement) {
        const summary = element('summary', '', 'Shader source');
        summary.append(this.summaryNote);
        this.copyButton.type = 'button';
        // The source scrolls inside its box, so the box takes the keyboard focus to scroll by keys.
        this.body.tabIndex = 0;
        this.body.setAttribute('role', 'region');
        this.body.setAttribute('aria-label', 'Shader source, scrollable');
        this.copyButton.addEventListener('click', () => this.copy());
        details.append(summary, element('div', 'code-toolbar'), this.body);
        details.querySelector('.code-toolbar')!.append(this.copyButton);
        details.addEventListener('toggle', () => this.render());
    }

    show(scene: LinkedShader, defines: Defines, source: string): void {
        this.shown = { scene, defines, source };
        const lines = source.split('\n').length - 1;
        const others = this.others.map(({ name, stages }) => `; ${name}: ${stages.map((stage) => stage.files.length).reduce((a, b) => a + b)} files`).join('');
        this.summaryNote.textContent = ` — ${scene.files.length} files, ${lines} lines as compiled${others}`;
        this.render();
    }

    /** Lists a second program the widget runs, its stages (vertex, fragment) in order, after the main one. */
    addProgram(name: string, stages: readonly LinkedShader[]): void {
        this.others.push({ name, stages });
        if (this.shown) this.show(this.shown.scene, this.shown.defines, this.shown.source);
    }

    private render(): void {
        if (!this.details.open || !this.shown) return;
        const { scene, defines } = this.shown;
        const blocks: HTMLElement[] = [
            this.block('knobs and switches, as currently set', [scene.version, ...defineLines(defines)], 1),
        ];
        for (const segment of scene.segments) {
            blocks.push(this.block(shaderPath(segment.path), segment.lines, segment.firstLine));
        }
        for (const { name, stages } of this.others) {
            for (const stage of stages) {
                // The entry's first line is its #version, which the linker keeps apart from its segments:
                // it heads the entry's first block when that block starts on line 2, else a block of its own.
                const [first] = stage.segments;
                const joined = first.path === stage.entry && first.firstLine === 2;
                if (!joined) blocks.push(this.block(`${name}: ${shaderPath(stage.entry)}`, [stage.version], 1));
                stage.segments.forEach((segment, i) => {
                    const lines = joined && i === 0 ? [stage.version, ...segment.lines] : segment.lines;
                    blocks.push(this.block(`${name}: ${shaderPath(segment.path)}`, lines, joined && i === 0 ? 1 : segment.firstLine));
                });
            }
        }
        this.body.replaceChildren(...blocks);
    }

    private block(title: string, lines: string[], firstLine: number): HTMLElement {
        const block = element('section', 'code-file');
        const code = element('code');
        lines.forEach((line, i) => {
            const row = element('span', 'code-line');
            row.dataset.line = String(firstLine + i);
            row.append(...highlightLine(line), '\n');
            code.append(row);
        });
        const pre = element('pre');
        pre.append(code);
        block.append(element('h4', 'code-file-name', title), pre);
        return block;
    }

    private async copy(): Promise<void> {
        if (!this.shown) return;
        try {
            await navigator.clipboard.writeText(this.shown.source);
            this.copyButton.textContent = 'Copied';
        } catch {
            this.copyButton.textContent = 'Copy failed: select the text instead';
        }
        setTimeout(() => (this.copyButton.textContent = 'Copy source'), 1500);
    }
}
