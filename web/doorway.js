// <disc-doorway>: in progress.
export class DiscDoorway extends HTMLElement {}
