// Text from a scene (an object's name, which the user chose) put into HTML as text.
export function escapeHtml(s: string): string {
  return s.replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
}
