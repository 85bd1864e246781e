// Twin of shaders/scenes/domain-tricks.frag: one shape evaluated at a folded, repeated or waved
// point (Level 2), and what each trick does to the Lipschitz promise.
import { opMirror, opRepeat, opWave, waveLipschitz } from '../ops.ts';
import { sdBox2, sdCircle } from '../sdf.ts';
import { gradientLength2 } from '../analysis.ts';
import { planePixel, planePoint } from '../plane.ts';
import type { Vec2 } from '../vec.ts';
import { type Rgb, distanceColor, gradientColor } from '../color.ts';
import { drawLine } from '../draw.ts';
import type { Schema } from '../state.ts';
import { formatFixed } from '../format.ts';

export const TRICKS = ['repeat', 'mirror', 'wave'] as const;
export type Trick = (typeof TRICKS)[number];

export const DOMAIN = {
    halfHeight: 1.2,
    period: 0.8,
    repeatRadius: 0.22,
    mirrorRadius: 0.45,
    waveFrequency: 4,
    barHalfSize: [2.2, 0.15] as Vec2,
};

export type TrickState = { trick: Trick; shift: number; offset: number; amplitude: number; divideByL: boolean };

/** The field the figure shows; the shader's map(), case for case. */
export function trickField(s: TrickState): (p: Vec2) => number {
    switch (s.trick) {
        case 'repeat': {
            const period: Vec2 = [DOMAIN.period, DOMAIN.period];
            return (p) => {
                const q = opRepeat(p, period);
                return sdCircle([q[0] - s.shift, q[1]], DOMAIN.repeatRadius);
            };
        }
        case 'mirror':
            return (p) => {
                const q = opMirror(p);
                return sdCircle([q[0] - s.offset, q[1] - 0.1], DOMAIN.mirrorRadius);
            };
        case 'wave': {
            const scale = waveScale(s);
            return (p) => sdBox2(opWave(p, s.amplitude, DOMAIN.waveFrequency), DOMAIN.barHalfSize) / scale;
        }
    }
}

/** The divisor the wave's field gets: 1, or its Lipschitz constant when the reader asks for a bound. */
export function waveScale(s: TrickState): number {
    return s.divideByL ? waveLipschitz(s.amplitude, DOMAIN.waveFrequency) : 1;
}

/** What the GPU's gradient view measures at a pixel: |∇f| by central differences one pixel apart. */
export function trickGradient(s: TrickState, fragCoord: Vec2, resolution: Vec2): number {
    const p = planePoint(fragCoord, resolution, DOMAIN.halfHeight);
    return gradientLength2(trickField(s), p, planePixel(resolution, DOMAIN.halfHeight));
}

/**
 * The largest |∇f| over a grid of samples of the picture, as the readout reports it: at each pixel
 * centre, central differences one pixel apart (trickGradient's measure). The field is evaluated once
 * per pixel of the grid and its border, and each difference takes its neighbours: a quarter of the
 * evaluations, and one point reused instead of new arrays for each.
 */
export function largestGradient(s: TrickState, resolution: Vec2 = [160, 80]): number {
    const [width, height] = resolution;
    const pixel = planePixel(resolution, DOMAIN.halfHeight);
    const field = trickField(s);
    const stride = width + 2;
    const values = new Float64Array(stride * (height + 2));
    // The field coordinates of each column's and row's pixel centres, border included.
    const columns = Array.from({ length: stride }, (_, i) => planePoint([i - 0.5, 0.5], resolution, DOMAIN.halfHeight)[0]);
    const rows = Array.from({ length: height + 2 }, (_, i) => planePoint([0.5, i - 0.5], resolution, DOMAIN.halfHeight)[1]);
    const p: [number, number] = [0, 0];
    for (let y = 0; y < rows.length; y++) {
        p[1] = rows[y];
        for (let x = 0; x < stride; x++) {
            p[0] = columns[x];
            values[y * stride + x] = field(p);
        }
    }
    let largest = 0;
    for (let y = 1; y <= height; y++) {
        for (let x = 1; x <= width; x++) {
            const at = y * stride + x;
            largest = Math.max(largest, Math.hypot(values[at + 1] - values[at - 1], values[at + stride] - values[at - stride]) / (2 * pixel));
        }
    }
    return largest;
}

/** The picture without WebGL2, as the shader paints it: the field or its gradient length (guides left out). */
export function trickStillColor(fragCoord: Vec2, resolution: Vec2, s: TrickState, gradientView: boolean): Rgb {
    const p = planePoint(fragCoord, resolution, DOMAIN.halfHeight);
    const pixel = planePixel(resolution, DOMAIN.halfHeight);
    const d = trickField(s)(p);
    if (!gradientView) return distanceColor(d, pixel);
    return drawLine(gradientColor(trickGradient(s, fragCoord, resolution)), [1, 1, 1, 1], Math.abs(d), 0.6 * pixel, pixel);
}

const fixed2 = formatFixed(2);
export const DOMAIN_SCHEMA = {
    trick: {
        kind: 'choice', options: TRICKS, default: 'repeat' as Trick, label: 'trick',
        optionLabels: { repeat: 'repeat (mod)', mirror: 'mirror (abs)', wave: 'wave (sin)' },
    },
    shift: {
        kind: 'number', min: 0, max: 0.4, default: 0,
        label: 'shift', description: "the circle's offset from the centre of its cell", step: 0.01, format: fixed2,
    },
    offset: {
        kind: 'number', min: -0.6, max: 1, default: 0.6,
        label: 'offset', description: "the circle's distance from the mirror", step: 0.01, format: fixed2,
    },
    amplitude: {
        kind: 'number', min: 0, max: 0.5, default: 0.25,
        label: 'a', description: 'amplitude of the wave', step: 0.01, format: fixed2,
    },
    divideByL: { kind: 'boolean', default: false, label: 'divide by L' },
    gradientView: { kind: 'boolean', default: false, label: 'gradient length |∇f|' },
} satisfies Schema;
