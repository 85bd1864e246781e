// What Save PNG writes and print shows: the stage as the reader sees it, flattened onto one canvas
// at the picture's own resolution. It spans the picture and any canvas beside it (the look-at
// camera's outside view); over them go the other visible canvases (a ray overlay), the SVG marks
// (the renderer's probe ring) and the text labels (p and q, a glyph's texture names), each where
// and as the page's styles put it.

/** One canvas, at `picture`'s drawing-buffer resolution, of every visible layer of `stage`. */
export function stagePicture(stage: HTMLElement, picture: HTMLCanvasElement): HTMLCanvasElement {
    const out = document.createElement('canvas');
    out.setAttribute('aria-label', picture.getAttribute('aria-label') ?? '');
    const context = out.getContext('2d');
    if (!context) return picture;
    const box = picture.getBoundingClientRect();
    if (box.width === 0 || box.height === 0) {
        [out.width, out.height] = [picture.width, picture.height];
        context.drawImage(picture, 0, 0);
        return out;
    }
    const layers = visibleLayers(stage, picture);
    const frame = unionBox([box, ...layers.filter((layer) => layer instanceof HTMLCanvasElement).map((layer) => layer.getBoundingClientRect())]);
    // From the page's CSS pixels to the out canvas's pixels.
    const sx = picture.width / box.width;
    const sy = picture.height / box.height;
    out.width = Math.round(frame.width * sx);
    out.height = Math.round(frame.height * sy);
    // Between canvases side by side, the stage's own background shows.
    context.fillStyle = getComputedStyle(stage).backgroundColor;
    context.fillRect(0, 0, out.width, out.height);
    context.drawImage(picture, Math.round((box.left - frame.left) * sx), Math.round((box.top - frame.top) * sy));
    context.setTransform(sx, 0, 0, sy, -frame.left * sx, -frame.top * sy);
    for (const layer of layers) {
        if (layer instanceof HTMLCanvasElement) drawCanvas(context, layer);
        else if (layer instanceof SVGCircleElement) drawCircle(context, layer);
        else if (layer instanceof HTMLElement) drawLabel(context, layer);
    }
    return out;
}

/** The smallest box that holds all of `boxes`. */
function unionBox(boxes: DOMRect[]): DOMRect {
    const [left, top] = [Math.min(...boxes.map((b) => b.left)), Math.min(...boxes.map((b) => b.top))];
    const [right, bottom] = [Math.max(...boxes.map((b) => b.right)), Math.max(...boxes.map((b) => b.bottom))];
    return new DOMRect(left, top, right - left, bottom - top);
}

function visibleLayers(stage: HTMLElement, picture: HTMLCanvasElement): Element[] {
    const canvases = [...stage.querySelectorAll('canvas')].filter((layer) => layer !== picture && layer.clientWidth > 0);
    const circles = [...stage.querySelectorAll('circle')];
    // Text labels are the stage's own children that hold only text; the message layer is not a label.
    const labels = [...stage.children].filter((child): child is HTMLElement =>
        child instanceof HTMLElement && !child.classList.contains('stage-message') && child.children.length === 0 && (child.textContent ?? '').trim() !== '');
    return [...canvases, ...circles, ...labels].filter((layer) => layer.checkVisibility());
}

function drawCanvas(context: CanvasRenderingContext2D, layer: HTMLCanvasElement): void {
    const box = layer.getBoundingClientRect();
    context.drawImage(layer, box.left, box.top, box.width, box.height);
}

function drawCircle(context: CanvasRenderingContext2D, circle: SVGCircleElement): void {
    const box = circle.getBoundingClientRect();
    const style = getComputedStyle(circle);
    context.beginPath();
    context.arc(box.left + box.width / 2, box.top + box.height / 2, box.width / 2, 0, 2 * Math.PI);
    if (style.fill !== 'none') {
        context.fillStyle = style.fill;
        context.fill();
    }
    if (style.stroke !== 'none') {
        context.strokeStyle = style.stroke;
        context.lineWidth = parseFloat(style.strokeWidth) || 1;
        context.stroke();
    }
}

function drawLabel(context: CanvasRenderingContext2D, label: HTMLElement): void {
    const box = label.getBoundingClientRect();
    const style = getComputedStyle(label);
    context.save();
    if (style.backgroundColor !== 'rgba(0, 0, 0, 0)') {
        context.fillStyle = style.backgroundColor;
        context.beginPath();
        context.roundRect(box.left, box.top, box.width, box.height, parseFloat(style.borderTopLeftRadius) || 0);
        context.fill();
    }
    context.font = `${style.fontStyle} ${style.fontWeight} ${style.fontSize} ${style.fontFamily}`;
    context.fillStyle = style.color;
    context.textBaseline = 'middle';
    // A label drawn with a text shadow (p and q over a bright field) keeps a dark halo.
    if (style.textShadow !== 'none') {
        context.shadowColor = 'rgba(0, 0, 0, 0.9)';
        context.shadowBlur = 3;
    }
    const top = box.top + parseFloat(style.paddingTop);
    const bottom = box.bottom - parseFloat(style.paddingBottom);
    context.fillText(label.textContent ?? '', box.left + parseFloat(style.paddingLeft), (top + bottom) / 2);
    context.restore();
}
