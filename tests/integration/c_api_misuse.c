/* c-api-misuse — calls the C API in a wrong order on purpose, for LanguageBindingsTest:
 *   before-create: tetherc_initialize() without a participant;
 *   finalize-twice CONFIG: ...createParticipant, finalize, finalize again. */
#include <tether/tetherc.h>

#include <stdio.h>
#include <string.h>

int main(int argc, char** argv) {
  if (argc >= 2 && strcmp(argv[1], "before-create") == 0) {
    tetherc_initialize();
  } else if (argc >= 3 && strcmp(argv[1], "finalize-twice") == 0) {
    tetherc_createParticipant("SolverOne", argv[2], 0, 1);
    tetherc_finalize();
    tetherc_finalize();
  } else {
    fprintf(stderr, "usage: c-api-misuse before-create | finalize-twice CONFIG\n");
    return 2;
  }
  return 0; /* not reached: the misuse ends the process with status 1 */
}
