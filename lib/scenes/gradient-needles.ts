// Twin of shaders/scenes/gradient-needles.frag: the field, its lattice of needles, the three
// estimators with their cost, the analytic gradient the estimates are scored against, and the
// still picture drawn without WebGL2.
import { type Field2, gradientCentral2, gradientForward2, gradientSimplex2 } from '../analysis.ts';
import { sdBox2, sdCircle, sdSegment } from '../sdf.ts';
import { opUnion } from '../ops.ts';
import { planePixel, planePoint } from '../plane.ts';
import { type Rgb, distanceColor, mixRgb } from '../color.ts';
import { drawLine } from '../draw.ts';
import type { Vec2 } from '../vec.ts';
import type { Schema } from '../state.ts';
import { formatExponent } from '../format.ts';

export const ESTIMATORS = ['forward', 'central', 'simplex'] as const;
export type Estimator = (typeof ESTIMATORS)[number];

export const NEEDLES = {
    halfHeight: 1,
    spacing: 0.125,
    circle: { centre: [-0.55, 0.07] as Vec2, radius: 0.5 },
    box: { centre: [0.58, -0.13] as Vec2, halfSize: [0.46, 0.36] as Vec2 },
    /** h in field units, the picture being 2 units tall. The top is a hair above 10^−0.3 ≈ 0.5, so that the log
     *  slider's last step of 0.05 lands on it despite rounding. */
    hRange: [1e-6, 0.50119] as const,
    /** An estimate is called true to a distance when its length is within this share of 1. */
    lengthTolerance: 0.05,
};

export const GRADIENT_NEEDLES_SCHEMA = {
    estimator: {
        kind: 'choice', options: ESTIMATORS, default: 'central' as Estimator, label: 'estimator',
        optionLabels: { forward: 'forward differences', central: 'central differences', simplex: 'tetrahedral (a triangle in 2D)' },
    },
    h: {
        kind: 'number', min: NEEDLES.hRange[0], max: NEEDLES.hRange[1], default: 1e-3,
        label: 'h', description: 'the offset h between the samples', step: 0.05, scale: 'log', format: formatExponent,
    },
} satisfies Schema;

/** Field evaluations per needle, in 2D (in 3D they are 4, 6 and 4). */
export const EVALUATIONS: Record<Estimator, number> = { forward: 3, central: 4, simplex: 3 };

const ESTIMATE: Record<Estimator, (map: Field2, p: Vec2, h: number) => Vec2> = {
    forward: gradientForward2, central: gradientCentral2, simplex: gradientSimplex2,
};

export function needleField(p: Vec2): number {
    const { circle, box } = NEEDLES;
    return opUnion(sdCircle([p[0] - circle.centre[0], p[1] - circle.centre[1]], circle.radius), sdBox2([p[0] - box.centre[0], p[1] - box.centre[1]], box.halfSize));
}

/** The exact gradient, from whichever shape is nearer (at a crease of min or a medial axis, one side's). */
export function analyticGradient(p: Vec2): Vec2 {
    const { circle, box } = NEEDLES;
    const c: Vec2 = [p[0] - circle.centre[0], p[1] - circle.centre[1]];
    const q: Vec2 = [p[0] - box.centre[0], p[1] - box.centre[1]];
    if (sdCircle(c, circle.radius) <= sdBox2(q, box.halfSize)) {
        const r = Math.hypot(c[0], c[1]);
        return r > 0 ? [c[0] / r, c[1] / r] : [0, 0];
    }
    const d: Vec2 = [Math.abs(q[0]) - box.halfSize[0], Math.abs(q[1]) - box.halfSize[1]];
    const sign: Vec2 = [Math.sign(q[0]) || 1, Math.sign(q[1]) || 1];
    if (d[0] > 0 || d[1] > 0) {
        const o: Vec2 = [Math.max(d[0], 0), Math.max(d[1], 0)];
        const r = Math.hypot(o[0], o[1]);
        return [(sign[0] * o[0]) / r, (sign[1] * o[1]) / r];
    }
    return d[0] > d[1] ? [sign[0], 0] : [0, sign[1]];
}

export function estimateGradient(estimator: Estimator, p: Vec2, h: number): Vec2 {
    return ESTIMATE[estimator](needleField, p, h);
}

/** The shader's cellCentre: the lattice cell's needle sits at its middle. */
export function cellCentre(cell: Vec2): Vec2 {
    return [(cell[0] + 0.5) * NEEDLES.spacing, (cell[1] + 0.5) * NEEDLES.spacing];
}

/** The cells whose needle centre is inside a picture of this aspect: the first one and how many across and up. */
export function visibleCells(resolution: Vec2): { first: Vec2; columns: number; rows: number } {
    const { spacing, halfHeight } = NEEDLES;
    const halfWidth = (halfHeight * resolution[0]) / resolution[1];
    const firstX = Math.ceil(-halfWidth / spacing - 0.5), lastX = Math.floor(halfWidth / spacing - 0.5);
    const firstY = Math.ceil(-halfHeight / spacing - 0.5), lastY = Math.floor(halfHeight / spacing - 0.5);
    return { first: [firstX, firstY], columns: lastX - firstX + 1, rows: lastY - firstY + 1 };
}

export function isTrueLength(g: Vec2): boolean {
    return Math.abs(Math.hypot(g[0], g[1]) - 1) <= NEEDLES.lengthTolerance;
}

/** The angle between an estimate and the exact gradient, in degrees; 180 when the estimate has no direction. */
export function angularError(estimate: Vec2, exact: Vec2): number {
    const len = Math.hypot(estimate[0], estimate[1]);
    if (!(len > 0) || !Number.isFinite(len)) return 180;
    const cosine = (estimate[0] * exact[0] + estimate[1] * exact[1]) / (len * Math.hypot(exact[0], exact[1]));
    return (Math.acos(Math.min(1, Math.max(-1, cosine))) * 180) / Math.PI;
}

export type NeedleSummary = { needles: number; trueLength: number; meanError: number; worstError: number; worstCell: Vec2 };

/** Scores estimates, one per visible cell in rows from `first`, against the exact gradient at each centre. */
export function summarizeNeedles(estimates: (cell: Vec2) => Vec2, resolution: Vec2): NeedleSummary {
    const { first, columns, rows } = visibleCells(resolution);
    const summary: NeedleSummary = { needles: 0, trueLength: 0, meanError: 0, worstError: -1, worstCell: first };
    for (let j = 0; j < rows; j++) {
        for (let i = 0; i < columns; i++) {
            const cell: Vec2 = [first[0] + i, first[1] + j];
            const g = estimates(cell);
            const error = angularError(g, analyticGradient(cellCentre(cell)));
            summary.needles++;
            if (isTrueLength(g)) summary.trueLength++;
            summary.meanError += error;
            if (error > summary.worstError) [summary.worstError, summary.worstCell] = [error, cell];
        }
    }
    summary.meanError /= Math.max(summary.needles, 1);
    return summary;
}

const TRUE_LENGTH: Rgb = [0.35, 0.68, 1];
const DEGRADED: Rgb = [1, 0.55, 0.16];

/** The picture without WebGL2, as the shader paints it, with float64 estimates and the ringed cell. */
export function needleStillColor(fragCoord: Vec2, resolution: Vec2, estimator: Estimator, h: number, ringed: Vec2): Rgb {
    const { halfHeight, spacing } = NEEDLES;
    const p = planePoint(fragCoord, resolution, halfHeight);
    const pixel = planePixel(resolution, halfHeight);
    const field = distanceColor(needleField(p), pixel);
    const grey = (field[0] + field[1] + field[2]) * 0.3333;
    let color = mixRgb([0.04, 0.05, 0.07], mixRgb([grey, grey, grey], field, 0.45), 0.5);
    const cell: Vec2 = [Math.floor(p[0] / spacing), Math.floor(p[1] / spacing)];
    const centre = cellCentre(cell);
    const g = estimateGradient(estimator, centre, h);
    const len = Math.hypot(g[0], g[1]);
    const ink = isTrueLength(g) ? TRUE_LENGTH : DEGRADED;
    const dir: Vec2 = len > 0 && len < 1e30 ? [g[0] / len, g[1] / len] : [0, 0];
    const tip: Vec2 = [centre[0] + 0.4 * spacing * dir[0], centre[1] + 0.4 * spacing * dir[1]];
    const tail: Vec2 = [centre[0] - 0.4 * spacing * dir[0], centre[1] - 0.4 * spacing * dir[1]];
    const halfWidth = Math.max(0.6 * pixel, 0.012 * spacing);
    color = drawLine(color, [0.02, 0.03, 0.05, 0.7], sdSegment(p, tail, tip), halfWidth + pixel, pixel);
    color = drawLine(color, [...ink, 1], sdSegment(p, tail, tip), halfWidth, pixel);
    color = drawLine(color, [...ink, 1], Math.hypot(p[0] - tip[0], p[1] - tip[1]), 2.2 * halfWidth + pixel, pixel);
    const ring = Math.abs(Math.hypot(p[0] - centre[0], p[1] - centre[1]) - 0.46 * spacing);
    return cell[0] === ringed[0] && cell[1] === ringed[1] ? drawLine(color, [1, 1, 1, 1], ring, 0.7 * pixel, pixel) : color;
}
