// Typesets the TeX in a page as native MathML at build time: \( … \) inline, \[ … \] display.
import temml from 'temml';

const ENTITIES = { '&lt;': '<', '&gt;': '>', '&amp;': '&', '&quot;': '"', '&#39;': "'" };

export function typesetMath(html, page) {
    const out = html.replace(/\\\[([\s\S]+?)\\\]|\\\(([\s\S]+?)\\\)/g, (_, display, inline) => {
        const tex = (display ?? inline).replace(/&(lt|gt|amp|quot|#39);/g, (entity) => ENTITIES[entity]);
        try {
            const mathml = temml.renderToString(tex, { displayMode: display !== undefined, throwOnError: true });
            // The site's CSP allows no inline styles; the stylesheet gives .tml-display its display.
            return mathml.replace(' style="display:block math;"', '');
        } catch (error) {
            throw new Error(`${page}: cannot typeset \\(${tex}\\): ${error.message}`);
        }
    });
    const inlineStyle = /<math[^>]*\sstyle=/.exec(out);
    if (inlineStyle) throw new Error(`${page}: typeset maths carries an inline style, which the CSP forbids`);
    return out;
}
