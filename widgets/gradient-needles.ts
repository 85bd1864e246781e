// widgets/gradient-needles.ts — Level 4: the gradient of a distance field estimated on the GPU at a
// lattice of needles, with the offset h and the estimator to choose; the readout scores the GPU's own
// float32 estimates (read back) against the exact gradient, so it always describes the picture. While
// the reader moves a knob the estimates come back a frame or two later, and the ring and the readout
// follow then; a still (Save PNG, print, tests) waits for them.
import { GLWidget, type ProgramSpec, type Target } from './base/gl-widget.ts';
import { type Program, setUniforms } from '../lib/gl/program.ts';
import { EVALUATIONS, GRADIENT_NEEDLES_SCHEMA, type NeedleSummary, cellCentre, estimateGradient, needleStillColor, summarizeNeedles, visibleCells } from '../lib/scenes/gradient-needles.ts';
import type { Vec2 } from '../lib/vec.ts';
import scene from '../shaders/scenes/gradient-needles.frag';
import { paintPixels } from './base/still.ts';
import { FloatReadback } from './parts/float-readback.ts';
import { addReadout } from './parts/knobs.ts';
import { showText } from './parts/figure.ts';

const NO_RING: Vec2 = [1e6, 1e6];

export default class GradientNeedles extends GLWidget<typeof GRADIENT_NEEDLES_SCHEMA> {
    private readonly readout: HTMLOutputElement;
    private readback: FloatReadback | null = null;
    private summary: { key: string; result: NeedleSummary | null } = { key: '', result: null };
    /** The key of the estimates on their way back, if any. */
    private awaited: string | null = null;

    constructor(figure: HTMLElement) {
        super(figure, GRADIENT_NEEDLES_SCHEMA);
        this.bindChoice('estimator');
        this.bindSlider('h');
        this.readout = addReadout(this.parts.knobs, 'how far the estimated gradients are from the exact ones');
    }

    /** The last readout's numbers (tests compare them with the picture). */
    get lastSummary(): NeedleSummary | null {
        return this.summary.result;
    }

    protected override setup(gl: WebGL2RenderingContext): void {
        this.readback = new FloatReadback(gl, scene);
        this.summary = { key: '', result: null };
        this.awaited = null;
    }

    protected programSpec(): ProgramSpec {
        return { scene, defines: { ESTIMATOR_FORWARD: this.state.estimator === 'forward', ESTIMATOR_SIMPLEX: this.state.estimator === 'simplex' } };
    }

    protected draw(gl: WebGL2RenderingContext, program: Program, target: Target): void {
        // The first picture waits for its scores, so it never shows without its ring and readout.
        const resolution: Vec2 = [target.width, target.height];
        const soon = target.live && this.summary.key !== '';
        const summary = soon ? this.summary.result : this.measure(program, resolution);
        setUniforms(gl, program, { u_resolution: resolution, u_h: this.state.h, u_ringed: summary?.worstCell ?? NO_RING });
        gl.drawArrays(gl.TRIANGLES, 0, 3);
        if (soon) this.measureSoon(program, resolution);
    }

    protected override hasFallback(): boolean {
        return true;
    }

    protected override drawFallback(context: CanvasRenderingContext2D, width: number, height: number): void {
        const { estimator, h } = this.state;
        const summary = summarizeNeedles((cell) => estimateGradient(estimator, cellCentre(cell), h), [width, height]);
        paintPixels(context, width, height, (fragCoord) => needleStillColor(fragCoord, [width, height], estimator, h, summary.worstCell));
        this.show(summary, 'in float64 on the CPU');
    }

    /** Reads the GPU's estimate at every visible needle back and scores it, waiting for it; once per state and aspect. */
    private measure(program: Program, resolution: Vec2): NeedleSummary | null {
        const { key, cells, defines, uniforms } = this.needleRead(resolution);
        if (key === this.summary.key) return this.summary.result;
        const data = this.readback?.available ? this.readback.read(defines, uniforms, cells.columns, cells.rows, program) : null;
        return this.score(key, data, resolution);
    }

    /** For a new state or aspect, starts the read that scores it in a later task (and draws again if the ring moves). */
    private measureSoon(program: Program, resolution: Vec2): void {
        const { key, cells, defines, uniforms } = this.needleRead(resolution);
        if (key === this.summary.key || key === this.awaited) return;
        if (!this.readback?.available) return void this.score(key, null, resolution);
        this.awaited = key;
        const readback = this.readback;
        // In a task after this frame, so the frame does not wait for the read's pass.
        setTimeout(() => {
            if (this.awaited !== key) return; // a newer state has started its own read
            void readback.readSoon(defines, uniforms, cells.columns, cells.rows, program).then((data) => this.landed(key, data, resolution));
        });
    }

    /** A read started by measureSoon is back (null: it could not be made): scored, and drawn again if the ring moves. */
    private landed(key: string, data: Float32Array | null, resolution: Vec2): void {
        if (this.awaited !== key) return;
        this.awaited = null;
        const ringedBefore = this.summary.result?.worstCell;
        const ringed = data ? this.score(key, data, resolution)?.worstCell : undefined;
        if (ringed?.[0] !== ringedBefore?.[0] || ringed?.[1] !== ringedBefore?.[1]) this.invalidate();
    }

    private needleRead(resolution: Vec2) {
        const cells = visibleCells(resolution);
        return {
            key: `${this.state.estimator} ${this.state.h} ${cells.first} ${cells.columns} ${cells.rows}`, cells,
            defines: { ...this.programSpec().defines, NEEDLE_READBACK: true }, uniforms: { u_h: this.state.h, u_firstCell: cells.first },
        };
    }

    /** Scores the estimates read back (null: none could be), keeps the scores for this key and shows them. */
    private score(key: string, data: Float32Array | null, resolution: Vec2): NeedleSummary | null {
        const { first, columns } = visibleCells(resolution);
        const result = data && summarizeNeedles((cell) => {
            const i = ((cell[1] - first[1]) * columns + (cell[0] - first[0])) * 4;
            return [data[i], data[i + 1]];
        }, resolution);
        this.summary = { key, result };
        this.show(result, 'on the GPU in float32');
        return result;
    }

    private show(summary: NeedleSummary | null, where: string): void {
        const { estimator } = this.state;
        if (!summary) {
            showText(this.readout, `${EVALUATIONS[estimator]} evaluations per needle. This GPU cannot hand its float estimates back, so they are not scored.`);
            return;
        }
        const degrees = (x: number) => `${x < 0.01 ? x.toExponential(1) : x.toPrecision(3)}°`;
        this.readout.textContent =
            `${EVALUATIONS[estimator]} evaluations per needle, estimated ${where}. ` +
            `${summary.trueLength} of ${summary.needles} needles have length within 5 % of 1. ` +
            `Angle to the exact gradient: mean ${degrees(summary.meanError)}, worst ${degrees(summary.worstError)} (ringed).`;
    }
}
