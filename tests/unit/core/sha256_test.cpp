#include <doctest/doctest.h>

#include <string>

#include "rv/core/sha256.hpp"

namespace fw = rv;

// FIPS 180-4 examples (NIST "SHA256.pdf", CSRC example values) and the NIST CAVP byte vectors.
TEST_CASE("sha256 matches the FIPS 180-4 / NIST test vectors") {
  struct Vector {
    std::string message;
    const char* digest;
  };
  const Vector vectors[] = {
      {"abc", "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"},
      {"", "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"},
      {"abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq",  // 448 bits
       "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1"},
      {"abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmnoijklmnopjklmnopqklmnopqr"
       "lmnopqrsmnopqrstnopqrstu",  // 896 bits
       "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1"},
      {std::string(1'000'000, 'a'),
       "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0"},
  };
  for (const auto& v : vectors) {
    CAPTURE(v.message.size());
    CHECK(fw::sha256_hex(v.message) == v.digest);
  }
}

TEST_CASE("sha256 gives the same digest however the input is split") {
  // Every split point of messages around the 55/56/64-byte padding boundaries.
  for (std::size_t length : {0U, 1U, 55U, 56U, 57U, 63U, 64U, 65U, 119U, 120U, 128U, 200U}) {
    std::string message(length, '\0');
    for (std::size_t i = 0; i < length; ++i)
      message[i] = static_cast<char>(i * 7 + 3);
    const std::string whole = fw::sha256_hex(message);
    for (std::size_t split = 0; split <= length; ++split) {
      fw::Sha256 hash;
      hash.update(std::string_view(message).substr(0, split));
      hash.update(std::string_view(message).substr(split));
      REQUIRE(fw::to_hex(hash.finish()) == whole);
    }
  }
  // finish() resets: the object hashes a new message afterwards.
  fw::Sha256 hash;
  hash.update("xyz");
  (void)hash.finish();
  hash.update("abc");
  CHECK(fw::to_hex(hash.finish()) ==
        "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST_CASE("a copied sha256 continues from the same state, and the original is unchanged") {
  // What the session store's durable file does: a digest of the bytes so far (a copy
  // finished) while the writer goes on hashing.
  fw::Sha256 hash;
  hash.update("ab");
  fw::Sha256 copy = hash;
  copy.update("c");
  CHECK(fw::to_hex(copy.finish()) ==
        "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  hash.update("c");
  CHECK(fw::to_hex(hash.finish()) ==
        "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  fw::Sha256 assigned;
  assigned.update("unrelated");
  assigned = copy;  // copy was reset by finish(): the empty message
  CHECK(fw::to_hex(assigned.finish()) ==
        "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}
