// What went wrong, in words, whatever was thrown: an Error's message, else the value as text.
// Every message that quotes a failure says it this way.
export function reasonOf(error: unknown): string {
  return error instanceof Error ? error.message : String(error);
}
