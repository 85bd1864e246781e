// widgets/renderer.ts — Level 4's showpiece: the landing hero held still and assembled stage by
// stage. Only the stages switched on are compiled in (lib/render/stages.ts); a cost bar shows the
// map() evaluations per pixel the GPU counted by stage; a probe picks a pixel and draws its marches.
import { GLWidget, type ProgramSpec, type Target } from '../lib/widget.ts';
import { type Program, setUniforms } from '../lib/gl/program.ts';
import { HERO, heroStillColor } from '../lib/scenes/hero.ts';
import { stageProgram } from '../lib/render/stages.ts';
import { type RenderKnobs, plainStageColor } from '../lib/render/shading.ts';
import { type Probe, probePixel } from '../lib/render/probe.ts';
import type { Vec2 } from '../lib/vec.ts';
import scene from '../shaders/scenes/renderer.frag';
import { marchDefines } from './parts/march-knobs.ts';
import { CostLegend } from './parts/cost-legend.ts';
import { CostBar } from './parts/cost-bar.ts';
import { ProbeSlice } from './parts/probe-slice.ts';
import { StageSwitches } from './parts/stage-switches.ts';
import { ShadowKnobs } from './parts/shadow-knobs.ts';
import { ProbePicker } from './parts/probe-picker.ts';
import { RENDERER_SCHEMA, bufferSize, probeFragCoord, probeReadout, stagesOf } from './parts/renderer-state.ts';
import { paintPixels } from './parts/fallback.ts';
import { element } from './parts/figure.ts';

const RESOLUTION_SCALE = 0.5; // as the hero: a quarter of the pixels, scaled up by CSS
const COST_SAMPLE = 0.25; // the cost readback draws this share of the width and height

export default class Renderer extends GLWidget<typeof RENDERER_SCHEMA> {
    private readonly switches: StageSwitches;
    private readonly shadowKnobs: ShadowKnobs;
    private readonly legend: CostLegend;
    private readonly legendBox: HTMLElement;
    private readonly costBar: CostBar;
    private readonly slice: ProbeSlice;
    private readonly picker: ProbePicker;
    private readonly readout = element('p', 'probe-readout');
    private costPending = false;
    /** The probed pixel's marches (the twin's), and the pixel and drawing buffer they are for. */
    probe: Probe | null = null;
    probeTarget: { fragCoord: Vec2; resolution: Vec2 } | null = null;

    constructor(figure: HTMLElement) {
        super(figure, RENDERER_SCHEMA);
        const side = element('div', 'renderer-side');
        this.parts.stage.after(side);
        this.slice = new ProbeSlice(side);
        this.readout.setAttribute('aria-live', 'polite');
        side.append(this.readout);
        this.costBar = new CostBar(side);
        this.switches = new StageSwitches(this.parts.knobs, (stages) => this.set(stages));
        this.shadowKnobs = new ShadowKnobs(this.parts.knobs, this.state, (patch) => this.set(patch));
        this.legendBox = element('div', 'renderer-legend');
        this.parts.knobs.append(this.legendBox);
        this.legend = new CostLegend(this.legendBox);
        this.picker = new ProbePicker(this.parts.stage, () => [this.state.probeX, this.state.probeY], (probeX, probeY) => this.set({ probeX, probeY }));
        this.stateChanged();
    }

    get knobs(): RenderKnobs {
        const { penumbra, k, shadowSteps, shadowOffset } = this.state;
        return { stages: stagesOf(this.state), penumbra, k, shadowSteps, shadowOffset };
    }

    protected override resolutionScale(): number {
        return RESOLUTION_SCALE;
    }

    protected override stateChanged(): void {
        this.switches.show(this.state);
        this.shadowKnobs.show(this.state);
        this.legend.show(this.state.costView, HERO.march.maxSteps);
        this.legendBox.hidden = !this.state.costView; // the key of hit, miss and out of steps is first light's, not this picture's
        this.picker.show([this.state.probeX, this.state.probeY]);
        const resolution = bufferSize(this.parts.canvas, RESOLUTION_SCALE);
        this.probeTarget = { fragCoord: probeFragCoord(this.state, resolution), resolution };
        const probe = probePixel(this.probeTarget.fragCoord, resolution, this.knobs);
        this.probe = probe;
        this.slice.draw(probe, this.state.k);
        this.readout.textContent = probeReadout(probe);
        this.slice.canvas.setAttribute('aria-label', `Slice through the probed pixel's ray and the sun: ${this.readout.textContent}`);
        this.scheduleCost();
    }

    protected override setup(): void {
        this.scheduleCost();
    }

    protected programSpec(): ProgramSpec {
        const { scene: pruned, defines } = stageProgram(scene, stagesOf(this.state), { penumbra: this.state.penumbra, costView: this.state.costView });
        return { scene: pruned, defines: { ...marchDefines(HERO.march), ...defines } };
    }

    protected draw(gl: WebGL2RenderingContext, program: Program, target: Target): void {
        setUniforms(gl, program, {
            u_resolution: [target.width, target.height],
            u_time: HERO.stillTime,
            u_shadowK: this.state.k,
            u_shadowOffset: this.state.shadowOffset,
            u_shadowSteps: this.state.shadowSteps,
        });
        gl.drawArrays(gl.TRIANGLES, 0, 3);
    }

    /** After a change, once: the GPU counts every pixel's evaluations by stage on a smaller frame. */
    private scheduleCost(): void {
        if (this.costPending) return;
        this.costPending = true;
        setTimeout(() => {
            this.costPending = false;
            if (!this.gl || this.gl.isContextLost()) return;
            const canvas = this.parts.canvas;
            const width = Math.max(8, Math.round(canvas.width * COST_SAMPLE));
            const height = Math.max(4, Math.round(canvas.height * COST_SAMPLE));
            try {
                const { data } = this.renderPixels(width, height, { float: true, defines: { COST_OUTPUT: true } });
                const sums = [0, 0, 0, 0];
                for (let i = 0; i < data.length; i++) sums[i % 4] += data[i];
                this.costBar.show(sums.map((sum) => sum / (width * height)), 2 * HERO.march.maxSteps);
            } catch (error) {
                // Without float targets the counts cannot be read back; the picture does not need them.
                this.costBar.unavailable(error instanceof Error ? error.message : String(error));
            }
        }, 0);
    }

    protected override drawFallback(context: CanvasRenderingContext2D, width: number, height: number): void {
        const knobs = this.knobs;
        const small = Math.min(1, Math.sqrt(6_000 / (width * height)));
        const w = Math.max(1, Math.round(width * small));
        const h = Math.max(1, Math.round(height * small));
        const canvas = element('canvas');
        [canvas.width, canvas.height] = [w, h];
        const smallContext = canvas.getContext('2d');
        if (!smallContext) return;
        const full = knobs.stages.has('materials');
        paintPixels(smallContext, w, h, (fragCoord) => (full ? heroStillColor(fragCoord, [w, h], HERO.stillTime) : plainStageColor(fragCoord, [w, h], knobs)));
        context.imageSmoothingQuality = 'high';
        context.drawImage(canvas, 0, 0, width, height);
    }
}
