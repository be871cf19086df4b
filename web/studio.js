// <minkowski-studio>: in progress.
export class MinkowskiStudio extends HTMLElement {}
