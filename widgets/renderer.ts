// widgets/renderer.ts — Level 4's showpiece: the landing hero held still and assembled stage by
// stage. Only the stages switched on are compiled in (lib/render/stages.ts); a cost bar shows the
// map() evaluations per pixel the GPU counted by stage; a probe picks a pixel and draws its marches.
// While the probe or a knob moves the frame-time governor may draw fewer pixels; at rest it draws them all.
import { FullscreenWidget } from './base/fullscreen-widget.ts';
import type { ProgramSpec } from './base/gl-widget.ts';
import { HERO, heroStillColor } from '../lib/scenes/hero.ts';
import { RENDERER_SCHEMA, stagesOf } from '../lib/scenes/renderer.ts';
import { stageProgram } from '../lib/render/stages.ts';
import { type RenderKnobs, plainStageColor } from '../lib/render/shading.ts';
import { type Probe, probePixel } from '../lib/render/probe.ts';
import type { Vec2 } from '../lib/vec.ts';
import scene from '../shaders/scenes/renderer.frag';
import { marchDefines } from '../lib/march-knobs.ts';
import { CostLegend, EVALUATIONS_TOP } from './parts/cost-legend.ts';
import { CostBar } from './parts/cost-bar.ts';
import { ProbeSlice } from './parts/probe-slice.ts';
import { StageSwitches } from './parts/stage-switches.ts';
import { ProbePicker } from './parts/probe-picker.ts';
import { probeFragCoord, probeReadout } from './parts/renderer-state.ts';
import { drawingBufferSize } from './parts/input.ts';
import { FrameGovernor } from './parts/frame-governor.ts';
import { element, showText } from './parts/figure.ts';
import { afterNextFrame } from './parts/after-frame.ts';

const COST_SAMPLE = 0.125; // the cost readback draws this share of the full picture's width and height
const STILL_PIXELS = 6_000; // without WebGL2 the twin paints about this many pixels, scaled up

export default class Renderer extends FullscreenWidget<typeof RENDERER_SCHEMA> {
    private readonly switches: StageSwitches;
    private readonly legend: CostLegend;
    private readonly legendBox: HTMLElement;
    private readonly costBar: CostBar;
    private readonly slice: ProbeSlice;
    private readonly picker: ProbePicker;
    private readonly readout = element('p', 'probe-readout');
    protected override readonly governor = new FrameGovernor(() => this.invalidate(), () => this.scheduleCost());
    private costPending = false;
    private gl: WebGL2RenderingContext | null = null; // the cost is read back only where a context already exists
    /** The probed pixel's marches (the twin's), and the pixel and drawing buffer they are for. */
    probe: Probe | null = null;
    probeTarget: { fragCoord: Vec2; resolution: Vec2 } | null = null;

    constructor(figure: HTMLElement) {
        super(figure, scene, RENDERER_SCHEMA);
        const side = element('div', 'renderer-side');
        this.parts.stage.after(side);
        this.slice = new ProbeSlice(side);
        this.readout.setAttribute('aria-live', 'polite');
        side.append(this.readout);
        this.costBar = new CostBar(side);
        this.switches = new StageSwitches(this.parts.knobs, (stages) => this.set(stages));
        const row = element('div', 'shadow-knobs');
        this.parts.knobs.append(row);
        for (const key of ['k', 'shadowSteps', 'shadowOffset'] as const) this.bindSlider(key, row).input.addEventListener('input', () => this.governor.moved());
        this.bindChoice('penumbra', row);
        this.bindToggle('costView', row);
        this.legendBox = element('div', 'renderer-legend');
        this.parts.knobs.append(this.legendBox);
        this.legend = new CostLegend(this.legendBox, 'map() evaluations per pixel, all stages together', EVALUATIONS_TOP);
        this.picker = new ProbePicker(this.parts.stage, () => [this.state.probeX, this.state.probeY], (probeX, probeY) => {
            this.governor.moved();
            this.set({ probeX, probeY });
        });
    }

    get knobs(): RenderKnobs {
        const { penumbra, k, shadowSteps, shadowOffset } = this.state;
        return { stages: stagesOf(this.state), penumbra, k, shadowSteps, shadowOffset };
    }

    protected override stateChanged(): void {
        this.switches.show(this.state);
        this.scheduleCost();
    }

    /** The legend, the probe's ring, its marches (the twin's), their slice and readout: after the frame's draw call, while the GPU draws. */
    protected override showReadouts(): void {
        this.legend.show(this.state.costView, HERO.march.maxSteps);
        this.legendBox.hidden = !this.state.costView; // the key of hit, miss and out of steps is first light's, not this picture's
        this.picker.show([this.state.probeX, this.state.probeY]);
        // The probe is the still's pixel: the picture at rest is drawn at full resolution.
        const resolution = drawingBufferSize(this.parts.canvas);
        this.probeTarget = { fragCoord: probeFragCoord(this.state, resolution), resolution };
        const probe = probePixel(this.probeTarget.fragCoord, resolution, this.knobs);
        this.probe = probe;
        this.slice.draw(probe, this.state.k);
        showText(this.readout, probeReadout(probe));
        this.slice.canvas.setAttribute('aria-label', `Slice through the probed pixel's ray and the sun: ${this.readout.textContent}`);
    }

    protected override setup(gl: WebGL2RenderingContext): void {
        this.gl = gl;
        this.scheduleCost();
    }

    /** The scene pruned to the stages that are on: a stage switched off leaves no line behind. */
    protected override programSpec(): ProgramSpec {
        const { scene: pruned, defines } = stageProgram(scene, stagesOf(this.state), { penumbra: this.state.penumbra, costView: this.state.costView });
        return { scene: pruned, defines: { ...marchDefines(HERO.march), ...defines } };
    }

    protected uniforms() {
        return { u_time: HERO.stillTime, u_shadowK: this.state.k, u_shadowOffset: this.state.shadowOffset, u_shadowSteps: this.state.shadowSteps };
    }

    /**
     * After a change, once: the GPU counts every pixel's evaluations by stage on a smaller frame. The count
     * (some 3.5 ms on llvmpipe) runs after the frame that shows the change, so the picture does not wait for it, and
     * not while the picture moves: the governor's rest asks for it again.
     */
    private scheduleCost(): void {
        if (this.costPending) return;
        this.costPending = true;
        afterNextFrame(() => {
            this.costPending = false;
            if (!this.gl || this.gl.isContextLost() || this.governor.moving) return;
            const [fullWidth, fullHeight] = drawingBufferSize(this.parts.canvas);
            const width = Math.max(8, Math.round(fullWidth * COST_SAMPLE));
            const height = Math.max(4, Math.round(fullHeight * COST_SAMPLE));
            try {
                const { data } = this.renderPixels(width, height, { float: true, defines: { COST_OUTPUT: true } });
                const sums = [0, 0, 0, 0];
                for (let i = 0; i < data.length; i++) sums[i % 4] += data[i];
                this.costBar.show(sums.map((sum) => sum / (width * height)), 2 * HERO.march.maxSteps);
            } catch (error) {
                // Without float targets the counts cannot be read back; the picture does not need them.
                this.costBar.unavailable(error instanceof Error ? error.message : String(error));
            }
        });
    }

    /** Without WebGL2: the twin's picture of the stages that are on, the hero's own once materials are. */
    protected override stillColor(fragCoord: Vec2, resolution: Vec2) {
        const knobs = this.knobs;
        return knobs.stages.has('materials') ? heroStillColor(fragCoord, resolution, HERO.stillTime) : plainStageColor(fragCoord, resolution, knobs);
    }

    protected override stillPixels(): number {
        return STILL_PIXELS;
    }
}
