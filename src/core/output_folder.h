#pragma once

// The folder an output file goes into, made ready before any work: every command creates a
// missing output folder as `mkdir -p` does, and refuses one that cannot be a folder (a file
// in the way, no permission) before it renders, tessellates or plots anything.

#include <string>
#include <vector>

namespace flypath {

// What prepareOutputFolder() did: the folders it created, outermost first (empty when the
// folder existed already).
struct PreparedFolder {
  std::string folder;                // the file's folder ("." for a bare file name)
  std::vector<std::string> created;  // e.g. {"out", "out/frames"} for out/frames/f_####.png
};

// Makes the folder of `file` exist and checks that a file can be created in it, with
// `mkdir -p` semantics: missing folders are created from the outermost in (mode 0777 less the
// umask), existing ones are kept. The check is a real one: a temporary file
// (core/atomic_file.h's name) is created in the folder and removed, so permissions, read-only
// file systems and ACLs all count, whoever runs it (root included).
//
// Throws IoError located at `file` ("cannot write the file: out/a is a file, not a folder",
// "cannot write the file: cannot create the folder out/a: Permission denied", "cannot write
// the file: cannot create a file in the folder out: Read-only file system") when a component
// of the folder exists as something other than a folder, a folder cannot be created, or the
// folder does not take a file. Then nothing is left behind: folders created by this call are
// removed again.
PreparedFolder prepareOutputFolder(const std::string& file);

}  // namespace flypath
