// Work a change asks for that the picture does not wait on: it runs in a task after the next frame,
// once that frame's callbacks have drawn the change.
export function afterNextFrame(task: () => void): void {
    requestAnimationFrame(() => setTimeout(task));
}
