// What a link that cannot be read throws, the scene links (link.ts) and the teaching view's
// (teach/state.ts) alike: its message says what is wrong with the link, for the page to show.
export class LinkError extends Error {}
