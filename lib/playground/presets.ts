// The playground's starting points: GLSL map sources in shaders/playground/presets/, each one a
// reader's program (no includes: the library calls are found and linked for it), and the list the
// reader starts from, with their own code in it.
import heroSource from '../../shaders/playground/presets/hero.glsl' with { type: 'text' };
import mengerSource from '../../shaders/playground/presets/menger.glsl' with { type: 'text' };
import repeatSource from '../../shaders/playground/presets/repeat.glsl' with { type: 'text' };
import sphereSource from '../../shaders/playground/presets/sphere.glsl' with { type: 'text' };

export type Preset = { id: string; title: string; source: string };

export const PRESETS: readonly Preset[] = [
    { id: 'sphere', title: 'A blank sphere', source: sphereSource },
    { id: 'hero', title: 'The landing page’s shapes', source: heroSource },
    { id: 'repeat', title: 'A field repeated', source: repeatSource },
    { id: 'menger', title: 'A Menger sponge by folding', source: mengerSource },
];

/** An entry of the "Start from" list: a preset, or code the playground keeps for the reader. */
export type Start = Preset;

/**
 * The "Start from" list: the code the reader last typed and the code of the link they opened, each
 * kept one step away whatever they choose next, then the presets.
 */
export function startList(kept: { yours: string | null; linked: string | null }): Start[] {
    const list: Start[] = [];
    if (kept.yours !== null) list.push({ id: 'yours', title: 'Your code', source: kept.yours });
    if (kept.linked !== null && kept.linked !== kept.yours) list.push({ id: 'link', title: 'The link’s code', source: kept.linked });
    return [...list, ...PRESETS];
}
