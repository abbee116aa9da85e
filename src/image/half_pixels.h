#pragma once

// Float to half conversion of frame pixels for EXR files: F16C where the CPU has it, with the
// very bits OpenEXR's own conversion (Imath) gives.

#include <cstddef>
#include <cstdint>

namespace flypath::image {

// Writes the IEEE 754 binary16 bits of each of the `count` floats of `from` to `to`, rounded to
// the nearest half, ties to even (the only rounding OpenEXR and Imath have): numbers beyond
// half's range (|x| > 65519.99) become infinities, numbers below 2^-25 signed zeros, and the
// range between them half's denormals.
//
// The result is bit for bit that of Imath 3.1's bit-shifting imath_float_to_half() (what
// OpenImageIO, built without F16C as Debian's is, did when it converted flypath's float frames
// to half files), whatever the CPU: 8 values at a time with F16C's vcvtps2ph (round to nearest
// even) where the CPU has F16C and AVX (checked at run time, since flypath is built for every
// x86-64), the bit-shifting algorithm otherwise. The two differ only for NaNs, whose payload
// the bit-shifting algorithm keeps without setting the quiet bit; a block of 8 with a NaN takes
// that algorithm, so NaNs too have the same bits on every machine.
void floatsToHalves(const float* from, std::uint16_t* to, std::size_t count);

// The same by the bit-shifting algorithm alone, value by value (the reference for tests and
// benchmarks, and the path of CPUs without F16C).
void floatsToHalvesPortable(const float* from, std::uint16_t* to, std::size_t count);

// Whether floatsToHalves() runs F16C on this CPU.
bool halfConversionUsesF16c();

}  // namespace flypath::image
