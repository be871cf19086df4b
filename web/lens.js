// <jacobian-lens>: in progress.
export class JacobianLens extends HTMLElement {}
