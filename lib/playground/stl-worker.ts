// The STL export's worker: meshes a sampled field, scales it to the print's size and writes its
// binary STL off the main thread, so a large grid does not freeze the page. Answers each job with an StlAnswer.
import type { FieldGrid } from './marching-cubes.ts';
import { type Size, printStl } from './stl-print.ts';

export type StlJob = { grid: FieldGrid; side: number };
export type StlAnswer = { ok: true; stl: ArrayBuffer; size: Size } | { ok: false; message: string };

self.addEventListener('message', (event: MessageEvent<StlJob>) => {
    let answer: StlAnswer;
    try {
        answer = { ok: true, ...printStl(event.data.grid, event.data.side) };
    } catch (error) {
        answer = { ok: false, message: error instanceof Error ? error.message : String(error) };
    }
    self.postMessage(answer, { transfer: answer.ok ? [answer.stl] : [] });
});
