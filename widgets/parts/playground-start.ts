// The playground's "Start from" menu: choosing an entry loads it at once, as one edit that Ctrl-Z
// takes back, and the code the reader last typed (and the code of a link they opened) stays in the
// list across reloads, so no code of theirs is replaced without a way back.
import { type Start, startList } from '../../lib/playground/presets.ts';
import type { CodeEditor } from './code-editor.ts';
import { element } from './figure.ts';
import { playgroundStore } from './playground-store.ts';

export class StartMenu {
    readonly select = element('select');
    private ids = '';

    /** `load` compiles what was chosen. */
    constructor(parent: HTMLElement, private readonly editor: CodeEditor, private readonly load: (source: string) => void) {
        const label = element('label', 'playground-preset', 'Start from ');
        label.append(this.select);
        parent.append(label);
        // Text kept from before the list held the reader's code is theirs.
        if (!this.list().some((start) => start.source === editor.value)) playgroundStore.yours = editor.value;
        this.select.addEventListener('change', () => this.choose(this.select.value));
        this.show();
    }

    /** The reader typed: the editor's text is their code now. */
    typed(text: string): void {
        playgroundStore.yours = text;
        this.show();
    }

    /** A link was opened: its code is in the list and in the editor, and the reader's stays in the list. */
    openLink(source: string): void {
        playgroundStore.linked = source;
        this.editor.value = source;
        this.show();
    }

    private list(): Start[] {
        return startList({ yours: playgroundStore.yours, linked: playgroundStore.linked });
    }

    private choose(id: string): void {
        const start = this.list().find((entry) => entry.id === id);
        if (!start || start.source === this.editor.value) return;
        this.editor.replaceAll(start.source);
        this.load(start.source);
        this.show();
    }

    /** The list as it stands, the editor's text chosen in it. */
    private show(): void {
        const list = this.list();
        const ids = list.map((start) => start.id).join(' ');
        if (ids !== this.ids) {
            this.ids = ids;
            this.select.replaceChildren(...list.map((start) => Object.assign(element('option', '', start.title), { value: start.id })));
        }
        this.select.value = list.find((start) => start.source === this.editor.value)?.id ?? 'yours';
    }
}
