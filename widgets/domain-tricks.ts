// widgets/domain-tricks.ts — Level 2, "Folding space": repetition with mod, mirroring with abs and a
// sine-wave bend, with a gradient-length view that shows where a trick breaks the Lipschitz promise.
import { FullscreenWidget } from './base/fullscreen-widget.ts';
import { DOMAIN, DOMAIN_SCHEMA, TRICKS, largestGradient, trickStillColor, waveScale } from '../lib/scenes/domain-tricks.ts';
import { waveLipschitz } from '../lib/ops.ts';
import { formatFixed } from '../lib/format.ts';
import type { Vec2 } from '../lib/vec.ts';
import scene from '../shaders/scenes/domain-tricks.frag';
import { type Slider, addReadout } from './parts/knobs.ts';
import { element, showText } from './parts/figure.ts';
import { afterNextFrame } from './parts/after-frame.ts';

const fixed2 = formatFixed(2);

export default class DomainTricks extends FullscreenWidget<typeof DOMAIN_SCHEMA> {
    private readonly shift: Slider;
    private readonly offset: Slider;
    private readonly amplitude: Slider;
    private readonly divide: HTMLInputElement;
    private readonly formula: HTMLOutputElement;
    private readonly honesty: HTMLOutputElement;
    private readonly verdictText: HTMLSpanElement;
    private readonly measuredText: HTMLSpanElement;
    private measured: object | null = null; // the state the largest |∇f| was last measured for

    constructor(figure: HTMLElement) {
        super(figure, scene, DOMAIN_SCHEMA);
        this.bindChoice('trick');
        this.shift = this.bindSlider('shift');
        this.offset = this.bindSlider('offset');
        this.amplitude = this.bindSlider('amplitude');
        this.divide = this.bindToggle('divideByL');
        this.bindToggle('gradientView');
        this.formula = addReadout(this.parts.knobs, 'the field');
        this.honesty = addReadout(this.parts.knobs, 'what the trick does to the Lipschitz promise');
        this.verdictText = element('span');
        this.measuredText = element('span');
        this.honesty.append(this.verdictText, this.measuredText);
    }

    /** The trick's own knobs show at once, as every control does: a Tab pressed next finds them. */
    protected override stateChanged(): void {
        const s = this.state;
        this.shift.input.parentElement!.hidden = s.trick !== 'repeat';
        this.offset.input.parentElement!.hidden = s.trick !== 'mirror';
        this.amplitude.input.parentElement!.hidden = s.trick !== 'wave';
        this.divide.parentElement!.hidden = s.trick !== 'wave';
        this.measureAfterFrame();
    }

    protected override showReadouts(): void {
        showText(this.formula, this.describeField());
        showText(this.verdictText, this.verdict());
    }

    /**
     * The largest |∇f|, measured by the twin over 13,000 points (about 2.6 ms), in a task after the
     * frame that shows the state: the frame does not wait for it, and in a drag only the latest state is measured.
     */
    private measureAfterFrame(): void {
        const state = this.state;
        if (this.measured === state) return;
        this.measured = state;
        afterNextFrame(() => {
            if (this.measured === state) showText(this.measuredText, ` · largest |∇f| on screen ≈ ${fixed2(largestGradient(state))}`);
        });
    }

    private describeField(): string {
        const s = this.state;
        if (s.trick === 'repeat') return `f(p) = sdCircle(opRepeat(p, vec2(0.8)) - vec2(${fixed2(s.shift)}, 0.0), 0.22)`;
        if (s.trick === 'mirror') return `f(p) = sdCircle(opMirror(p) - vec2(${fixed2(s.offset)}, 0.1), 0.45)`;
        const divisor = s.divideByL ? ` / ${fixed2(waveScale(s))}` : '';
        return `f(p) = sdBox2(opWave(p, ${fixed2(s.amplitude)}, 4.0), vec2(2.2, 0.15))${divisor}`;
    }

    private verdict(): string {
        const s = this.state;
        if (s.trick === 'repeat') {
            return s.shift === 0
                ? 'exact, L = 1: every copy sits centred in its cell, so the nearest copy is always the one in the cell the point falls in'
                : 'broken: the circle is off-centre, so the field jumps at the cell borders and no constant L holds';
        }
        if (s.trick === 'mirror') return mirrorVerdict(s.offset);
        const L = waveLipschitz(s.amplitude, DOMAIN.waveFrequency);
        if (s.amplitude === 0) return 'exact, L = 1: no wave, no stretch';
        return s.divideByL
            ? `a bound, L = 1: the wave stretches space by up to ${fixed2(L)}, and dividing by that undoes it`
            : `not a bound, L = ${fixed2(L)}: the wave stretches space and the field can overstate distance by up to ${Math.round(100 * (L - 1))} %`;
    }

    protected override defines() {
        return { GRADIENT_VIEW: this.state.gradientView };
    }

    protected uniforms() {
        const s = this.state;
        return { u_trick: TRICKS.indexOf(s.trick), u_shift: s.shift, u_offset: s.offset, u_amplitude: s.amplitude, u_scale: waveScale(s) };
    }

    protected override stillColor(fragCoord: Vec2, resolution: Vec2) {
        return trickStillColor(fragCoord, resolution, this.state, this.state.gradientView);
    }
}

/** abs keeps only the right half-plane's part of the circle and shows it twice; where the circle sits decides what is left. */
function mirrorVerdict(offset: number): string {
    const radius = DOMAIN.mirrorRadius;
    if (offset <= -radius) return 'nothing to draw, L = 1: the circle lies wholly left of the mirror, and abs only ever reads the right half';
    if (offset === 0) return 'exact, L = 1: the circle is centred on the mirror, so its reflection is itself';
    if (offset >= radius) return 'exact, L = 1: the circle keeps to its own side of the mirror';
    return offset > 0
        ? 'a bound, L = 1: abs never stretches space, but the circle crosses the mirror, so its left side is replaced by a reflection of its right'
        : 'a bound, L = 1: the circle\'s centre is left of the mirror, so only the cap right of it is kept, and with its reflection it makes a lens';
}
