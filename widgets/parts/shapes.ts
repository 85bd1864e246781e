// A picture drawn as a list of 2D shapes in its canvas's pixels (y down): filled discs, circles'
// outlines and lines, each with its ink, painted in order over an opaque background. The GPU draws
// the list (widgets/parts/gl-shapes.ts); without WebGL2, paintShapes draws it on a 2D canvas.
// The list is packed as the GPU reads it and kept from frame to frame: a view of a few hundred shapes
// made again in every frame of a drag made as many objects, and the collections they cost took about
// a millisecond every few frames.

/** Red, green and blue from 0 to 255, and the opacity from 0 to 1. */
export type Ink = readonly [number, number, number, number];

const SHAPE_KIND = { disc: 0, circle: 1, line: 2 } as const;
/** RGBA texels a shape takes (as shaders/draw/shapes.vert reads them): its geometry, its kind and width, its ink. */
export const TEXELS_PER_SHAPE = 3;
const FLOATS_PER_SHAPE = 4 * TEXELS_PER_SHAPE;
/** Shapes in a row of the shapes' texture (as shapes.vert's SHAPES_PER_ROW): 1536 texels, within the 2048 that every WebGL2 allows. */
export const SHAPES_PER_ROW = 512;
export const FLOATS_PER_ROW = FLOATS_PER_SHAPE * SHAPES_PER_ROW;

export class ShapeList {
    /** Per shape: its geometry (a disc's or a circle's centre and radius, or a line's two ends), its kind and width, its ink; room for whole rows. */
    data = new Float32Array(FLOATS_PER_ROW);
    count = 0;
    /** Changes whenever the list is cleared, so that a painter knows whether what it uploaded last is still this list. */
    revision = 0;
    private readonly inks: Ink[] = []; // each shape's, for the 2D canvas

    clear(): void {
        this.count = 0;
        this.revision++;
    }

    /** The number of rows of SHAPES_PER_ROW the list fills. */
    get rows(): number {
        return Math.ceil(this.count / SHAPES_PER_ROW);
    }

    disc(x: number, y: number, r: number, ink: Ink): void {
        this.push(SHAPE_KIND.disc, x, y, r, 0, 0, ink);
    }

    circle(x: number, y: number, r: number, width: number, ink: Ink): void {
        this.push(SHAPE_KIND.circle, x, y, r, 0, width, ink);
    }

    line(ax: number, ay: number, bx: number, by: number, width: number, ink: Ink): void {
        this.push(SHAPE_KIND.line, ax, ay, bx, by, width, ink);
    }

    inkOf(shape: number): Ink {
        return this.inks[shape];
    }

    private push(kind: number, g0: number, g1: number, g2: number, g3: number, width: number, ink: Ink): void {
        if ((this.count + 1) * FLOATS_PER_SHAPE > this.data.length) {
            const grown = new Float32Array(2 * this.data.length);
            grown.set(this.data);
            this.data = grown;
        }
        const d = this.data, o = this.count * FLOATS_PER_SHAPE;
        d[o] = g0; d[o + 1] = g1; d[o + 2] = g2; d[o + 3] = g3;
        d[o + 4] = kind; d[o + 5] = width;
        d[o + 8] = ink[0] / 255; d[o + 9] = ink[1] / 255; d[o + 10] = ink[2] / 255; d[o + 11] = ink[3];
        this.inks[this.count++] = ink;
    }
}

const cssColor = ([r, g, b, a]: Ink): string => `rgba(${r}, ${g}, ${b}, ${a})`;

/** Paints the lists in order on a 2D canvas; a run of shapes of one kind, width and ink is one path, inked once. */
export function paintShapes(c: CanvasRenderingContext2D, lists: readonly ShapeList[], background: Ink): void {
    c.fillStyle = cssColor(background);
    c.fillRect(0, 0, c.canvas.width, c.canvas.height);
    for (const list of lists) {
        const d = list.data;
        const kindAt = (shape: number) => d[shape * FLOATS_PER_SHAPE + 4];
        const widthAt = (shape: number) => d[shape * FLOATS_PER_SHAPE + 5];
        const sameInking = (a: number, b: number) => kindAt(a) === kindAt(b) && widthAt(a) === widthAt(b) && list.inkOf(a) === list.inkOf(b);
        for (let start = 0; start < list.count;) {
            let end = start;
            c.beginPath();
            for (; end < list.count && sameInking(end, start); end++) trace(c, d, end * FLOATS_PER_SHAPE);
            const ink = cssColor(list.inkOf(start));
            if (kindAt(start) === SHAPE_KIND.disc) {
                c.fillStyle = ink;
                c.fill();
            } else {
                c.strokeStyle = ink;
                c.lineWidth = widthAt(start);
                c.stroke();
            }
            start = end;
        }
    }
}

function trace(c: CanvasRenderingContext2D, d: Float32Array, o: number): void {
    if (d[o + 4] === SHAPE_KIND.line) {
        c.moveTo(d[o], d[o + 1]);
        c.lineTo(d[o + 2], d[o + 3]);
    } else {
        c.moveTo(d[o] + d[o + 2], d[o + 1]);
        c.arc(d[o], d[o + 1], d[o + 2], 0, 2 * Math.PI);
    }
}
