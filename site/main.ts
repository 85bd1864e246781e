// The site's one script: mounts each <figure data-widget="…"> with its widget module, loaded
// only on pages that show it.
import type { GLWidget } from '../widgets/base/gl-widget.ts';
import type { Schema } from '../lib/state.ts';

type AnyWidget = GLWidget<Schema>;
type WidgetModule = { default: new (figure: HTMLElement) => AnyWidget };

declare global {
    interface Window {
        /** Every mounted widget, for tests and the curious reader's console. */
        signedDistance: { widgets: Map<HTMLElement, AnyWidget> };
    }
}

const widgets = new Map<HTMLElement, AnyWidget>();
window.signedDistance = { widgets };

for (const figure of document.querySelectorAll<HTMLElement>('figure[data-widget]')) {
    const name = figure.dataset.widget ?? '';
    if (!/^[a-z0-9-]+$/.test(name)) continue;
    import(`../widgets/${name}.ts`)
        .then((module: WidgetModule) => widgets.set(figure, new module.default(figure)))
        .catch((error: unknown) => {
            figure.dataset.state = 'error';
            figure.append(Object.assign(document.createElement('p'), {
                className: 'stage-message stage-error',
                textContent: `This figure failed to start: ${error instanceof Error ? error.message : String(error)}`,
            }));
        });
}
