// The library at hand: every primitive and operator of the palette as a button with its call,
// its one-line use, its label (exact or bound, with L) and the level that taught it. Choosing one
// types its call at the editor's caret, as the reader would.
import { PALETTE, type PaletteEntry } from '../../lib/playground/palette.ts';
import { element } from './figure.ts';

const GROUPS: [PaletteEntry['group'], string][] = [['primitive', 'Shapes'], ['operator', 'Operators and folds']];

function label(entry: PaletteEntry): string {
    const kind = entry.kind === 'exact' ? 'exact' : entry.kind === 'bound' ? 'bound' : 'not a bound';
    return `${kind}, L = ${entry.lipschitz} · Level ${entry.level}`;
}

export function mountPalette(parent: HTMLElement, insert: (text: string) => void): HTMLDetailsElement {
    const details = element('details', 'playground-palette');
    details.append(element('summary', '', `The library: ${PALETTE.length} shapes and operators`));
    details.append(element('p', 'playground-palette-hint', 'Each button types its call at the caret in your code, as if you had typed it. A 2D shape takes two of p’s components and stands as a prism along the third.'));
    for (const [group, title] of GROUPS) {
        const list = element('ul', 'playground-palette-list');
        list.setAttribute('aria-label', title);
        for (const entry of PALETTE.filter((e) => e.group === group)) {
            const button = element('button', 'playground-palette-entry');
            button.type = 'button';
            button.append(element('code', 'playground-palette-call', entry.insert), element('span', 'playground-palette-use', entry.use), element('span', 'playground-palette-label', label(entry)));
            button.addEventListener('click', () => insert(entry.insert));
            const item = element('li');
            item.append(button);
            list.append(item);
        }
        details.append(element('h4', 'playground-palette-group', title), list);
    }
    parent.append(details);
    return details;
}
