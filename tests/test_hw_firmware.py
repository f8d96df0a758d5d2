"""The firmware image for the Arduino Uno: it builds with Debian's AVR toolchain and
Arduino core, and fits the ATmega328P."""

from hw_firmware import avr_sizes

# ATmega328P (datasheet): 32 KiB flash, of which the Uno's Optiboot bootloader keeps
# 512 bytes; 2 KiB SRAM.
FLASH = 32 * 1024 - 512
SRAM = 2 * 1024
STACK = 512  # bytes of SRAM left for the stack: the deepest path (send an INFO) uses ~250


def test_avr_image_fits_the_uno():
    s = avr_sizes()
    flash = s[".text"] + s[".data"]  # initialized data is stored in flash, copied at reset
    ram = s[".data"] + s[".bss"]
    print(f"AVR image: flash {flash} B of {FLASH} ({100 * flash / FLASH:.1f} %), static RAM "
          f"{ram} B of {SRAM} ({100 * ram / SRAM:.1f} %)")
    assert s[".text"] > 1000  # the firmware is in it, not an empty image
    assert flash <= FLASH
    assert ram <= SRAM - STACK
