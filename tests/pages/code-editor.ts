// The editor's test page (tests/pages/code-editor.html): the playground's editor on a figure
// panel with the sphere preset, every change it sends recorded with its time for the test to read.
import '../../styles/site.css';
import '../../styles/playground.css';
import { PRESETS } from '../../lib/playground/presets.ts';
import { type CodeEditor, mountCodeEditor } from '../../widgets/parts/code-editor.ts';

declare global {
    interface Window {
        editor: CodeEditor;
        changes: { source: string; at: number }[];
    }
}

window.changes = [];
window.editor = mountCodeEditor(document.getElementById('editor-figure')!, {
    label: 'Your scene’s GLSL',
    value: PRESETS[0].source,
    onChange: (source) => window.changes.push({ source, at: performance.now() }),
});
