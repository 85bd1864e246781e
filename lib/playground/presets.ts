// The playground's starting points: GLSL map sources in shaders/playground/presets/, each one a
// reader's program (no includes: the library calls are found and linked for it).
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
