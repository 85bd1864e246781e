// The STL worker bundled on its own (as the site would), for tests/pages/stl.html to start.
import '../../lib/playground/stl-worker.ts';
