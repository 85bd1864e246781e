// widgets/look-at-camera.ts — Level 4: a camera that orbits a target and looks at it through the
// look-at basis, with its focal length to choose; beside the picture, the scene from outside with
// the camera, its frustum and a sparse grid of its rays marching to where they land. While it is
// dragged the frame-time governor may draw fewer pixels and the outside view leaves out the grid rays'
// spheres; at rest both are drawn in full. The outside view is a second program in a context of its
// own (widgets/parts/gl-shapes.ts), drawn once the picture's pass is on its way to the GPU.
import { FullscreenWidget, type Uniforms } from './base/fullscreen-widget.ts';
import { LOOK, LOOK_AT_SCHEMA, type Orbit, fieldOfView, lookColor, orbitEye, ringWeight } from '../lib/scenes/look-at-camera.ts';
import { screenUv } from '../lib/scenes/first-light.ts';
import { type Rgb, mixRgb } from '../lib/color.ts';
import { formatFixed } from '../lib/format.ts';
import { marchDefines } from '../lib/march-knobs.ts';
import type { Vec2 } from '../lib/vec.ts';
import { clientSize } from './parts/input.ts';
import scene from '../shaders/scenes/look-at-camera.frag';
import { addReadout } from './parts/knobs.ts';
import { addOrbitDrag } from './parts/orbit-drag.ts';
import { OutsideView } from './parts/outside-view.ts';
import { SHAPE_SHADERS } from './parts/gl-shapes.ts';
import { FrameGovernor } from './parts/frame-governor.ts';
import { showText } from './parts/figure.ts';

const fixed2 = formatFixed(2);
const wrapDegrees = (a: number) => ((((a + 180) % 360) + 360) % 360) - 180;

export default class LookAtCamera extends FullscreenWidget<typeof LOOK_AT_SCHEMA> {
    private readonly readout: HTMLOutputElement;
    private readonly outside: OutsideView;
    // At rest the outside view draws its grid rays' spheres again, whatever the picture's scale.
    protected override readonly governor = new FrameGovernor(() => this.invalidate(), () => this.invalidate());

    constructor(figure: HTMLElement) {
        super(figure, scene, LOOK_AT_SCHEMA);
        this.outside = new OutsideView(figure, this.parts.stage, (step) => this.set({ pickX: this.state.pickX + step[0], pickY: this.state.pickY + step[1] }), () => this.invalidate());
        this.showProgramInPanel('outside view', SHAPE_SHADERS);
        // Dragging the slider is motion too (the slider's own listener has set the state by now).
        this.bindSlider('focal').input.addEventListener('input', () => this.governor.moved());
        this.readout = addReadout(this.parts.knobs, 'the camera');
        this.parts.canvas.setAttribute('aria-label', `${this.parts.canvas.getAttribute('aria-label') ?? ''}: drag, or use the arrow keys, to orbit the camera; point at a pixel to show its ray`);
        addOrbitDrag(this.parts.canvas, {
            rate: { perPixel: 0.4, perKey: 5 }, // degrees
            turn: ([azimuth, elevation]) => this.move({ azimuth: wrapDegrees(this.state.azimuth + azimuth), elevation: this.state.elevation + elevation }),
            point: (offset, size) => this.move(this.pickAt(offset, size)),
        });
    }

    private get orbit(): Orbit {
        return { azimuth: this.state.azimuth, elevation: this.state.elevation, focal: this.state.focal };
    }

    private get picked(): Vec2 {
        return [this.state.pickX, this.state.pickY];
    }

    /** A change from continuous input (a drag, a hover, a slider): the governor may draw it smaller until it rests. */
    private move(patch: Partial<Orbit> | { pickX: number; pickY: number }): void {
        this.governor.moved();
        this.set(patch);
    }

    private pickAt(offset: Vec2, size: Vec2): { pickX: number; pickY: number } {
        const [x, y] = screenUv([offset[0], size[1] - offset[1]], size);
        return { pickX: x, pickY: y };
    }

    protected override showReadouts(): void {
        const eye = orbitEye(this.orbit).map(fixed2).join(', ');
        showText(this.readout, `Field of view ${fieldOfView(this.state.focal).toFixed(0)}° across the shorter side. ` +
            `The camera stands at (${eye}), azimuth ${this.state.azimuth.toFixed(0)}°, elevation ${this.state.elevation.toFixed(0)}°, looking at the target.`);
    }

    protected override defines() {
        return marchDefines(LOOK.march);
    }

    protected uniforms(): Uniforms {
        return { u_eye: orbitEye(this.orbit), u_target: LOOK.target, u_focal: this.state.focal, u_picked: this.picked };
    }

    protected override stillColor(fragCoord: Vec2, resolution: Vec2): Rgb {
        const uv = screenUv(fragCoord, resolution);
        return mixRgb(lookColor(this.orbit, uv), LOOK.marker, ringWeight(uv, this.picked, Math.min(...resolution)));
    }

    protected override drawOverlay(): void {
        const [width, height] = clientSize(this.parts.canvas);
        this.outside.draw(this.orbit, width / Math.max(1, height), this.picked, this.governor.moving);
    }
}
