/* The firmware image on a simulated Arduino Uno: simavr's ATmega328P at 16 MHz, its UART0
 * bridged to a pseudo-terminal (simavr's uart_pty part), so `lsan hw run --port
 * /dev/pts/N` talks to the real image as to the board's USB serial line.
 *
 *   uno_pty build/lsan_surface.elf      prints "uno_pty: device at /dev/pts/N", runs
 *
 * The firmware sleeps between interrupts, and simavr's sleep callback waits out the
 * slept cycles in real time, so the simulated clock keeps to the wall clock. */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim_avr.h"
#include "sim_elf.h"
#include "parts/uart_pty.h"

static volatile sig_atomic_t stop = 0;
static void on_signal(int sig) { (void)sig; stop = 1; }

int main(int argc, char **argv) {
  if (argc != 2) {
    fprintf(stderr, "usage: uno_pty FIRMWARE.elf\n");
    return 2;
  }
  elf_firmware_t fw;
  memset(&fw, 0, sizeof fw);
  if (elf_read_firmware(argv[1], &fw) != 0) {
    fprintf(stderr, "uno_pty: cannot read %s\n", argv[1]);
    return 1;
  }
  strcpy(fw.mmcu, "atmega328p");  /* the Uno's MCU */
  fw.frequency = 16000000;       /* Hz, the Uno's crystal */
  avr_t *avr = avr_make_mcu_by_name(fw.mmcu);
  if (!avr) {
    fprintf(stderr, "uno_pty: simavr has no %s\n", fw.mmcu);
    return 1;
  }
  avr_init(avr);
  avr_load_firmware(avr, &fw);
  static uart_pty_t uart;
  uart_pty_init(avr, &uart);
  uart_pty_connect(&uart, '0');
  printf("uno_pty: device at %s\n", uart.port[0].slavename);
  fflush(stdout);
  signal(SIGINT, on_signal);
  signal(SIGTERM, on_signal);
  int state = cpu_Running;
  while (!stop && state != cpu_Done && state != cpu_Crashed) state = avr_run(avr);
  uart_pty_stop(&uart);
  if (state == cpu_Crashed) {
    fprintf(stderr, "uno_pty: the firmware crashed\n");
    return 1;
  }
  return 0;
}
