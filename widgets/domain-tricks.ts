// widgets/domain-tricks.ts — Level 2, "Folding space": repetition with mod, mirroring with abs and a
// sine-wave bend, with a gradient-length view that shows where a trick breaks the Lipschitz promise.
import { GLWidget, type ProgramSpec, type Target } from '../lib/widget.ts';
import { type Program, setUniforms } from '../lib/gl/program.ts';
import { DOMAIN, TRICKS, type Trick, largestGradient, trickStillColor, waveScale } from '../lib/scenes/domain-tricks.ts';
import { paintPixels } from './parts/fallback.ts';
import { waveLipschitz } from '../lib/ops.ts';
import scene from '../shaders/scenes/domain-tricks.frag';
import type { Schema } from '../lib/state.ts';
import { type Slider, addReadout, addSlider, addToggle, formatFixed } from './parts/knobs.ts';
import { type Choice, addChoice } from './parts/choice.ts';

const SCHEMA = {
    trick: { kind: 'choice', options: TRICKS, default: 'repeat' as Trick },
    shift: { kind: 'number', min: DOMAIN.shiftRange[0], max: DOMAIN.shiftRange[1], default: 0 },
    offset: { kind: 'number', min: DOMAIN.offsetRange[0], max: DOMAIN.offsetRange[1], default: 0.6 },
    amplitude: { kind: 'number', min: DOMAIN.amplitudeRange[0], max: DOMAIN.amplitudeRange[1], default: 0.25 },
    divideByL: { kind: 'boolean', default: false },
    gradientView: { kind: 'boolean', default: false },
} satisfies Schema;

const TRICK_LABELS: Record<Trick, string> = { repeat: 'repeat (mod)', mirror: 'mirror (abs)', wave: 'wave (sin)' };
const fixed2 = formatFixed(2);

export default class DomainTricks extends GLWidget<typeof SCHEMA> {
    private readonly trickChoice: Choice<Trick>;
    private readonly shift: Slider;
    private readonly offset: Slider;
    private readonly amplitude: Slider;
    private readonly divide: HTMLInputElement;
    private readonly gradient: HTMLInputElement;
    private readonly formula: HTMLOutputElement;
    private readonly honesty: HTMLOutputElement;

    constructor(figure: HTMLElement) {
        super(figure, SCHEMA);
        const knobs = this.parts.knobs;
        this.trickChoice = addChoice(knobs, 'trick', TRICKS.map((value) => ({ value, label: TRICK_LABELS[value] })), this.state.trick, (trick) => this.set({ trick }));
        this.shift = addSlider(knobs, {
            label: 'shift', description: "the circle's offset from the centre of its cell", ...SCHEMA.shift, step: 0.01,
            value: this.state.shift, format: fixed2, onInput: (shift) => this.set({ shift }),
        });
        this.offset = addSlider(knobs, {
            label: 'offset', description: "the circle's distance from the mirror", ...SCHEMA.offset, step: 0.01,
            value: this.state.offset, format: fixed2, onInput: (offset) => this.set({ offset }),
        });
        this.amplitude = addSlider(knobs, {
            label: 'a', description: 'amplitude of the wave', ...SCHEMA.amplitude, step: 0.01,
            value: this.state.amplitude, format: fixed2, onInput: (amplitude) => this.set({ amplitude }),
        });
        this.divide = addToggle(knobs, 'divide by L', this.state.divideByL, (divideByL) => this.set({ divideByL }));
        this.gradient = addToggle(knobs, 'gradient length |∇f|', this.state.gradientView, (gradientView) => this.set({ gradientView }));
        this.formula = addReadout(knobs, 'the field');
        this.honesty = addReadout(knobs, 'what the trick does to the Lipschitz promise');
        this.stateChanged();
    }

    protected override stateChanged(): void {
        const s = this.state;
        this.trickChoice.set(s.trick);
        this.shift.set(s.shift);
        this.offset.set(s.offset);
        this.amplitude.set(s.amplitude);
        this.divide.checked = s.divideByL;
        this.gradient.checked = s.gradientView;
        this.shift.input.parentElement!.hidden = s.trick !== 'repeat';
        this.offset.input.parentElement!.hidden = s.trick !== 'mirror';
        this.amplitude.input.parentElement!.hidden = s.trick !== 'wave';
        this.divide.parentElement!.hidden = s.trick !== 'wave';
        this.formula.textContent = this.describeField();
        this.honesty.textContent = `${this.verdict()} · largest |∇f| on screen ≈ ${fixed2(largestGradient(s))}`;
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
                ? 'exact, L = 1: every copy sits centred in its cell, so the nearest copy is always the own cell\'s'
                : 'broken: the circle is off-centre, so the field jumps at the cell borders and no constant L holds';
        }
        if (s.trick === 'mirror') {
            return s.offset >= DOMAIN.mirrorRadius
                ? 'exact, L = 1: the circle keeps to its own side of the mirror'
                : 'a bound, L = 1: abs never stretches space, but the circle crosses the mirror, so its left side is replaced by a reflection of its right';
        }
        const L = waveLipschitz(s.amplitude, DOMAIN.waveFrequency);
        if (s.amplitude === 0) return 'exact, L = 1: no wave, no stretch';
        return s.divideByL
            ? `a bound, L = 1: the wave stretches space by up to ${fixed2(L)}, and dividing by that undoes it`
            : `not a bound, L = ${fixed2(L)}: the wave stretches space and the field can overstate distance by up to ${Math.round(100 * (L - 1))} %`;
    }

    protected programSpec(): ProgramSpec {
        return { scene, defines: { GRADIENT_VIEW: this.state.gradientView } };
    }

    protected draw(gl: WebGL2RenderingContext, program: Program, target: Target): void {
        const s = this.state;
        setUniforms(gl, program, {
            u_resolution: [target.width, target.height],
            u_trick: TRICKS.indexOf(s.trick),
            u_shift: s.shift,
            u_offset: s.offset,
            u_amplitude: s.amplitude,
            u_scale: waveScale(s),
        });
        gl.drawArrays(gl.TRIANGLES, 0, 3);
    }

    protected override drawFallback(context: CanvasRenderingContext2D, width: number, height: number): void {
        paintPixels(context, width, height, (fragCoord) => trickStillColor(fragCoord, [width, height], this.state, this.state.gradientView));
    }
}
