// A picture drawn as a list of 2D shapes in its canvas's pixels (y down): filled discs, circles'
// outlines and lines, each with its ink, painted in order over an opaque background. The GPU draws
// the list (widgets/parts/gl-shapes.ts); without WebGL2, paintShapes draws it on a 2D canvas.
import type { Vec2 } from '../../lib/vec.ts';

/** Red, green and blue from 0 to 255, and the opacity from 0 to 1. */
export type Ink = readonly [number, number, number, number];

export type Shape =
    | { kind: 'disc' | 'circle'; centre: Vec2; r: number; width: number; ink: Ink }
    | { kind: 'line'; a: Vec2; b: Vec2; width: number; ink: Ink };

const cssColor = ([r, g, b, a]: Ink): string => `rgba(${r}, ${g}, ${b}, ${a})`;

/** Paints the shapes on a 2D canvas; a run of shapes of one kind, width and ink is one path, inked once. */
export function paintShapes(c: CanvasRenderingContext2D, shapes: readonly Shape[], background: Ink): void {
    c.fillStyle = cssColor(background);
    c.fillRect(0, 0, c.canvas.width, c.canvas.height);
    for (let start = 0; start < shapes.length;) {
        const first = shapes[start];
        let end = start;
        c.beginPath();
        for (; end < shapes.length && sameInking(shapes[end], first); end++) trace(c, shapes[end]);
        if (first.kind === 'disc') {
            c.fillStyle = cssColor(first.ink);
            c.fill();
        } else {
            c.strokeStyle = cssColor(first.ink);
            c.lineWidth = first.width;
            c.stroke();
        }
        start = end;
    }
}

function sameInking(a: Shape, b: Shape): boolean {
    return a.kind === b.kind && a.width === b.width && a.ink === b.ink;
}

function trace(c: CanvasRenderingContext2D, shape: Shape): void {
    if (shape.kind === 'line') {
        c.moveTo(...shape.a);
        c.lineTo(...shape.b);
    } else {
        c.moveTo(shape.centre[0] + shape.r, shape.centre[1]);
        c.arc(shape.centre[0], shape.centre[1], shape.r, 0, 2 * Math.PI);
    }
}
