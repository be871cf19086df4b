// Page-level cross-highlighting of the glossary terms: hovering or focusing a term marked term-cobstacle,
// term-robot or term-obstacle mutes the other roles in every widget on the page.
import { h } from './dom.js';

/** Says what focusing a term does: each term is described by a hidden note (aria-describedby) and a tooltip. */
function describeTerms(roles) {
  const words = { cobstacle: 'C-obstacles', robot: 'robots', obstacle: 'obstacles' };
  const describe = () => {
    for (const role of roles) {
      const text = `Highlights the ${words[role]} in every figure on this page and mutes the rest, while hovered or focused.`;
      let note = document.getElementById(`cs-term-${role}`);
      if (!note) {
        note = h('p', { id: `cs-term-${role}`, hidden: true, text });
        document.body.append(note);
      }
      for (const t of document.querySelectorAll(`.term-${role}`)) {
        if (!t.hasAttribute('aria-describedby')) t.setAttribute('aria-describedby', note.id);
        if (!t.hasAttribute('title')) t.setAttribute('title', text);
      }
    }
  };
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', describe, { once: true });
  else describe();
}

/** Page-level cross-highlighting: hovering a term marked term-cobstacle / term-robot / term-obstacle mutes the
 * other roles in every widget. */
export function installTermHighlighting() {
  if (window.__cspaceTerms) return;
  window.__cspaceTerms = true;
  const roles = ['cobstacle', 'robot', 'obstacle'];
  const roleOf = (el) => {
    const t = el?.closest?.('.term-cobstacle, .term-robot, .term-obstacle');
    return t ? roles.find((r) => t.classList.contains(`term-${r}`)) : null;
  };
  describeTerms(roles);
  const set = (role) => {
    document.documentElement.dataset.csFocus = role || '';
    for (const w of document.querySelectorAll('.cspace-widget')) w.setFocusRole?.(role || '');
  };
  document.addEventListener('pointerover', (e) => {
    const r = roleOf(e.target);
    if (r) set(r);
  });
  document.addEventListener('pointerout', (e) => {
    if (roleOf(e.target) && !roleOf(e.relatedTarget)) set('');
  });
  document.addEventListener('focusin', (e) => {
    const r = roleOf(e.target);
    if (r) set(r);
  });
  document.addEventListener('focusout', (e) => {
    if (roleOf(e.target)) set('');
  });
}
