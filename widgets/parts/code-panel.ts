// The code panel: one click shows the composed fragment shader a widget runs, file by file with
// headers and each file's own line numbers, the knob defines as currently set, and a copy button
// that copies the exact source string handed to the driver.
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
        this.summaryNote.textContent = ` — ${scene.files.length} files, ${lines} lines as compiled`;
        this.render();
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
