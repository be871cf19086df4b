// The elements' interface, written once: every element's attributes (with their type, default and what they
// accept), its events, its summary and (for a widget) its Python class's name. The elements read their observed attributes from here, the package's
// custom-elements.json and TypeScript declarations are generated from it (scripts/package.mjs, which adds the
// readout types from the widgets' own readouts), and the hostile-input sweep checks it covers every attribute.

/** An attribute: name, TypeScript type of its text's meaning, default (null: none), what it accepts, and an example
 * of another accepted value (the registry test sets it, removes it, and expects the default back). */
const attr = (name, type, dflt, description, example = null) => ({ name, type, default: dflt, description, example });

const PERMALINK = attr('permalink', 'boolean', null, 'Keep the state in the URL fragment (keyed by the id) and restore it on load.');
const WIDGET_EVENTS = [
  { name: 'readout', detail: 'Readout', description: 'After every change (each drag step); detail is the readout.' },
  { name: 'change', detail: 'Readout', description: 'Bubbles once for each edit the reader commits (a drag\'s end, a key, a control).' },
  { name: 'error', detail: '{ message: string }', description: 'A refused value: what is wrong and what is accepted; the previous state stays.' },
  { name: 'reset', detail: 'null', description: 'Reset put the widget back to the state its attributes describe.' },
];
const SCENE = attr('scene', 'string', null, 'A Workbench scene as JSON in the scene format; wins over preset.');

/** A member of an element beyond its attribute properties: name, TypeScript type (a method's signature as a function
 * type), what it does; `R` and `S` stand for the element's readout and state types, `E` for the element. */
const member = (name, type, description, readonly = false) => ({ name, type, description, readonly });
const WIDGET_MEMBERS = [
  member('readout', 'R | null', 'The widget\'s numbers (a frozen snapshot), or null before the first.', true),
  member('state', 'S | null', 'The permalink\'s state; assigning it (or any part of it) sets the widget.'),
  member('ready', 'Promise<E>', 'Resolves once the widget has its first readout (the `ready` event fires then too).', true),
  member('destroy', '() => void', 'Frees the wasm handle and every listener (removal from the page does it).'),
  member('reset', '() => void', 'Back to the state the attributes describe (the Reset button).'),
  member('settled', '() => Promise<R | null>', 'Resolves to the readout once deferred work is done (a certificate, a heading strip, the T³ counts).'),
  member('refreshTheme', '() => void', 'Re-reads the --cs-… colours (for pages that restyle them).'),
  member('savePng', '(options?: { legend?: boolean }) => void', 'Downloads every panel as one PNG, with the legend under them unless legend is false.'),
  member('saveSvg', '(options?: { legend?: boolean }) => void', 'Downloads every panel as one SVG (vectors, for print), with the legend unless legend is false.'),
  member('worldToScreen', '(x: number, y: number) => [number, number] | null', 'A world point (metres) on the first canvas, in CSS pixels.'),
  member('chartToScreen', '(d1: number, d2: number) => [number, number] | null', 'A chart point (degrees) on the second canvas, in CSS pixels.'),
];
const SCENE_MEMBER = member('scene', 'WorkbenchScene | null', 'The scene as an object in the scene format; assigning it replaces the scene (null: back to the preset).');

export const ELEMENTS = {
  'cspace-morph': {
    className: 'CspaceMorph',
    python: 'Morph',
    summary: 'The C-Space Morph: a two-link arm among obstacles beside its torus chart of joint angles (§3.2.2).',
    attributes: [
      attr('preset', "'micro' | 'workbench' | 'lab' | 'buried' | 'needle'", 'lab', 'A scene preset (buried: blocks a thick link can swallow whole, where an edge-crossing test goes wrong; needle: a sliver of C-obstacle the raster\'s path slips through between cell centres).', 'micro'),
      SCENE,
      attr('resolution', '1 | 2', '1', 'Degrees per cell of the torus raster.', '2'),
      attr('thickness', 'number', '0.03', 'The link radius in metres, 0 to 0.1.', '0.05'),
      attr('torus', "'on' | 'off'", 'on for the lab preset, off otherwise', 'The third panel: the raster glued into a torus in 3-D, turned by dragging, with Roll (the square into a cylinder, then the torus).', 'off'),
      attr('certify', "'on' | 'off'", 'off', 'Decide whole cells: certified free, mixed or certified occupied, with what that proves about connectivity and the query (§3.2.2).', 'on'),
      attr('refine', '0 | 1 | 2 | 3 | 4', '0', 'With certify on: split mixed cells into four this many times (4 on a 1° raster: 0.0625° cells).', '3'),
      attr('planner', "'off' | 'bfs' | 'dijkstra' | 'astar' | 'field' | 'prm' | 'rrt'", 'off', 'Run a planner on the raster between the query\'s start and goal, recorded step by step (breadth-first, Dijkstra, A*, a potential field, a PRM, an RRT).', 'astar'),
      attr('plan-step', "number | 'end'", 'end', 'How many steps of the planner\'s run to show (expansions, cells walked, or nodes).', '100'),
    ],
    flags: [PERMALINK, attr('autoplay', 'boolean', null, 'Start the seeded play motion (not under prefers-reduced-motion).')],
    members: [...WIDGET_MEMBERS, SCENE_MEMBER, member('torusToScreen', '(d1: number, d2: number) => [number, number] | null', 'A chart point (degrees) on the glued torus, in CSS pixels.')],
    events: WIDGET_EVENTS,
  },
  'minkowski-studio': {
    className: 'MinkowskiStudio',
    python: 'Studio',
    summary: 'The Minkowski Studio: the star algorithm, the SE(2) stack of C-obstacle slices and GJK (App. F).',
    attributes: [
      attr('preset', "'star' | 'contacts_f7'", 'star', 'A pair of polygons from the chapter.', 'contacts_f7'),
      attr('robot', 'string', null, 'A JSON vertex list [[x, y], …], convex and counterclockwise, 3 to 64 vertices.'),
      attr('obstacle', 'string', null, 'A JSON vertex list, as robot.'),
      attr('theta', 'number', '0', 'The robot\'s heading in degrees (within ±3600).', '30'),
      attr('at', "'qa' | 'qb'", null, 'With contacts_f7: one of the two placements of figure F.7.'),
      attr('mode', "'star' | 'stack' | 'gjk'", 'star', 'What the second panel shows.', 'gjk'),
    ],
    flags: [PERMALINK],
    members: [...WIDGET_MEMBERS, member('pose', '[number, number] | null', 'The robot\'s reference point in metres; assigning it moves the robot.'), member('vertexToScreen', "(body: 'robot' | 'obstacle', k: number) => [number, number] | null", 'Vertex k of a polygon on the plane, in CSS pixels.')],
    events: WIDGET_EVENTS,
  },
  'disc-doorway': {
    className: 'DiscDoorway',
    python: 'Doorway',
    summary: 'The disc doorway: a room, a doorway, a crate and three discs; the grown map and the path (§3.2.1).',
    attributes: [
      attr('radius', 'number', '0.11', 'Your disc\'s radius in metres, 0 to 0.5 (setting it selects your disc; removing it goes back to Rusty).', '0.3'),
      attr('disc', "'point' | 'rusty' | 'custom'", 'rusty', 'Which disc moves.', 'point'),
    ],
    flags: [PERMALINK],
    members: WIDGET_MEMBERS,
    events: WIDGET_EVENTS,
  },
  'jacobian-lens': {
    className: 'JacobianLens',
    python: 'Lens',
    summary: 'The Jacobian Lens: the velocity ellipse, the force map Jᵀ and the singular configurations (§3.8).',
    attributes: [
      attr('lengths', 'string', '[1, 1]', 'A JSON pair of positive link lengths.', '[1, 0.5]'),
      attr('theta1', 'number', '45', 'Joint angle θ1 in degrees.', '10'),
      attr('theta2', 'number', '90', 'Joint angle θ2 in degrees.', '20'),
      attr('transpose', 'boolean', 'false', 'Show the force map Jᵀ from the start.', 'true'),
      attr('qdot', 'string', '[1, 0]', 'A JSON pair of joint speeds (rad/s) for the tip velocity.', '[0, 1]'),
    ],
    flags: [PERMALINK],
    members: [...WIDGET_MEMBERS, member('toggleElbow', '() => void', 'The other elbow for the same tip.')],
    events: WIDGET_EVENTS,
  },
  'torus-slices': {
    className: 'TorusSlices',
    python: 'TorusSlices',
    summary: 'A three-link arm on T³ (Exercise 5): θ3-slices side by side and a stacked view that turns.',
    attributes: [
      attr('preset', "'workbench3' | 'micro' | 'workbench' | 'lab'", 'workbench3', 'A scene preset with a third link.', 'micro'),
      attr('scene', 'string', null, 'A Workbench scene as JSON; its first two links are used, the third is l3.'),
      attr('l3', 'number', '0.5', 'The third link\'s length, 0 to 0.8 m.', '0.3'),
      attr('resolution', '1 | 2 | 3', '2', 'Degrees per cell on every axis.', '3'),
      attr('slices', 'number', '3', 'How many θ3-slices to draw side by side, 1 to 6.', '2'),
      attr('q', 'string', '[90, -60, 0]', 'The arm\'s configuration [θ1, θ2, θ3] in degrees, snapped to cell centres.', '[0, 0, 0]'),
      attr('yaw', 'number', '-30', 'The stacked view\'s turn in degrees.', '20'),
    ],
    flags: [PERMALINK],
    members: [...WIDGET_MEMBERS, SCENE_MEMBER],
    events: WIDGET_EVENTS,
  },
  'heading-planner': {
    className: 'HeadingPlanner',
    python: 'HeadingPlanner',
    summary: 'A convex robot translating at a fixed heading (Exercise 6): QO(θ), its free space, a path, and the headings with a path.',
    attributes: [
      attr('preset', "'rod'", 'rod', 'A translation scene preset.'),
      attr('scene', 'string', null, 'A translation scene as JSON: robot, obstacles, bounds, theta_deg, start, goal.'),
      attr('theta', 'number', '0', 'The heading in degrees.', '45'),
      attr('pick', 'string', null, 'What the arrow keys move: an obstacle\'s name, start or goal.'),
    ],
    flags: [PERMALINK],
    members: [...WIDGET_MEMBERS, member('scene', 'TranslationScene | null', 'The translation scene as an object; assigning it replaces the scene (null: back to the preset).')],
    events: WIDGET_EVENTS,
  },
  'four-bar-linkage': {
    className: 'FourBarLinkage',
    python: 'FourBar',
    summary: 'A four-bar linkage (problem 3.7): its C-space as one closed curve or two on the torus, by Grashof\'s rule; toggles, a block cutting arcs, Grübler\'s count.',
    attributes: [
      attr('preset', "'crank-rocker' | 'non-grashof' | 'double-crank' | 'double-rocker' | 'change-point' | 'custom'", 'crank-rocker', 'Lengths of one Grashof class (custom: the lengths attribute\'s).', 'non-grashof'),
      attr('lengths', 'string', null, 'A JSON list [r1, r2, r3, r4] in metres: ground, crank, coupler, rocker; each 0.01 to 100, none longer than the other three together.', '[1, 0.6, 1.1, 0.9]'),
      attr('config', 'string', null, 'The configuration [θ2, θ4] in degrees; the nearest point of the C-space is taken.', '[0, 46.567463]'),
      attr('block', 'string', 'none', 'A 0.16 m square block centred at [x, y] metres, or none.', '[0.5, 0.7]'),
    ],
    flags: [PERMALINK],
    members: WIDGET_MEMBERS,
    events: WIDGET_EVENTS,
  },
  'cspace-predict': {
    className: 'CspacePredict',
    summary: 'Predict, then check: an exercise bound to a widget, with a hint and a worked answer from the readout.',
    attributes: [
      attr('for', 'string', null, 'The id of the widget the exercise checks on.'),
      attr('key', 'string', null, 'The readout value asked for, as a dotted path (ratio, rowCounts.180).'),
      attr('state', 'string', null, 'JSON in the permalink\'s format: what to set before reading.'),
      attr('tolerance', 'string', '2%', 'A relative ("5%") or absolute ("0.005") tolerance; 0 for counts.'),
      attr('choices', 'string', null, '"yes|no" or other answers: a truthy readout value is the first.'),
      attr('vary', 'string', null, 'JSON, a property and values: the answer is whether key changes across them.'),
      attr('embed', 'boolean', null, 'Check on a copy of the widget shown inside the exercise.'),
      attr('unit', 'string', null, 'Printed after numbers.'),
      attr('digits', 'number', '3', 'Decimals shown.'),
      attr('slide', 'string', null, 'The obstacle whose centre state sets: Check slides it there in view.'),
    ],
    flags: [],
    members: [member('check', '(options?: { shown?: boolean }) => Promise<PredictResult | null>', 'Checks the prediction typed (or, with shown, shows the answer without one).'), member('result', 'PredictResult | null', 'The last check\'s detail, or null.', true)],
    slots: [{ name: 'question', description: 'What the reader predicts.' }, { name: 'hint', description: 'Shown on request.' }, { name: 'solution', description: 'The worked answer, revealed by the check; its <output data-key> are filled from the readout.' }],
    events: [{ name: 'check', detail: '{ guess: number | string | null; value: unknown; answer: unknown; correct: boolean | null; shown: boolean }', description: 'After a check.' }],
  },
  'cspace-link': {
    className: 'CspaceLink',
    summary: 'A sentence that sets a widget to the state it describes, and checks the claim against the readout.',
    attributes: [
      attr('for', 'string', null, 'The widget\'s id.'),
      attr('state', 'string', null, 'JSON in the permalink\'s format.'),
      attr('expect', 'string', null, 'Optional JSON: the readout your sentence states, e.g. {"freeComponents": 1}. Numbers are compared to half a unit in the last decimal written (28.6 holds 28.63); after following, data-holds and el.holds say whether it held, and a console warning names any value that did not.'),
    ],
    flags: [],
    members: [member('follow', '() => Promise<unknown>', 'Sets the widget to the link\'s state and brings it into view; resolves to the readout.'), member('holds', 'boolean | null', 'Whether the readout agreed with expect the last time the link was followed.', true)],
    events: [{ name: 'follow', detail: '{ readout: unknown; holds: boolean; wrong: string[] }', description: 'After the link was followed.' }],
  },
};

/** The attributes an element observes, in the order they are applied. */
export const observed = (tag) => ELEMENTS[tag].attributes.map((a) => a.name);

/** The widgets (elements with a wasm handle and a readout). */
export const WIDGET_TAGS = Object.keys(ELEMENTS).filter((t) => ELEMENTS[t].events === WIDGET_EVENTS);
/** A CSS selector for every widget element (defined or not yet). */
export const WIDGET_SELECTOR = WIDGET_TAGS.join(', ');
