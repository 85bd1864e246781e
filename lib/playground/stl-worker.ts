// The STL export's worker: meshes a sampled field and writes its binary STL off the main thread,
// so a large grid does not freeze the page. Answers each grid with an StlAnswer.
import { type FieldGrid, marchingCubes } from './marching-cubes.ts';
import { binaryStl } from './stl.ts';

export type StlAnswer = { ok: true; stl: ArrayBuffer } | { ok: false; message: string };

self.addEventListener('message', (event: MessageEvent<FieldGrid>) => {
    let answer: StlAnswer;
    try {
        answer = { ok: true, stl: binaryStl(marchingCubes(event.data)) };
    } catch (error) {
        answer = { ok: false, message: error instanceof Error ? error.message : String(error) };
    }
    self.postMessage(answer, { transfer: answer.ok ? [answer.stl] : [] });
});
