// Every test here is collective: all ranks run it, and every rank reaches every communicator call
// (checks come after the calls, so a failure on one rank cannot leave the others waiting).
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "sim/parallel/communicator.hpp"
#include "tests/parallel/bytes.hpp"

using sim::parallel::Communicator;
using sim::parallel::MpiSession;

namespace {

// What rank `from` sends to rank `to`: a length that is zero for some pairs, one pair large enough
// to leave MPI's eager protocol (64 KiB), and bytes that name both ends.
std::vector<std::byte> message(int from, int to) {
  std::size_t length = static_cast<std::size_t>((from + 2 * to) % 4) * 7;
  if (from == 1 && to == 0) length = 300'000;
  std::vector<std::byte> bytes(length);
  for (std::size_t k = 0; k < length; ++k) bytes[k] = static_cast<std::byte>((from * 31 + to * 7 + k) & 0xff);
  return bytes;
}

}  // namespace

TEST(Communicator, SizeIsTheLaunchersAndRanksAreDistinct) {
  Communicator comm;
  const char* launched = std::getenv("OMPI_COMM_WORLD_SIZE");
  EXPECT_EQ(MpiSession::active(), launched != nullptr);
  EXPECT_EQ(comm.size(), launched ? std::atoi(launched) : 1);
  const auto ranks = comm.allgather(test_support::to_bytes(std::vector<int>{comm.rank()}));
  ASSERT_EQ(ranks.size(), static_cast<std::size_t>(comm.size()));
  for (int r = 0; r < comm.size(); ++r)
    EXPECT_EQ(test_support::from_bytes<int>(ranks[r]), std::vector<int>{r});
}

TEST(Communicator, ExchangeDeliversEachBufferToItsRankEmptyOnesIncluded) {
  Communicator comm;
  std::vector<std::vector<std::byte>> send(comm.size());
  for (int to = 0; to < comm.size(); ++to) send[to] = message(comm.rank(), to);
  const auto received = comm.exchange(send);
  ASSERT_EQ(received.size(), static_cast<std::size_t>(comm.size()));
  for (int from = 0; from < comm.size(); ++from)
    EXPECT_EQ(received[from], message(from, comm.rank())) << "from rank " << from;
}

TEST(Communicator, ExchangeOfNothingAtAllReturnsEmptyBuffers) {
  Communicator comm;
  const auto received = comm.exchange(std::vector<std::vector<std::byte>>(comm.size()));
  ASSERT_EQ(received.size(), static_cast<std::size_t>(comm.size()));
  for (const auto& buffer : received) EXPECT_TRUE(buffer.empty());
}

TEST(Communicator, ExchangeRefusesAWrongNumberOfBuffers) {
  Communicator comm;  // refused before any MPI call, so on every rank alike
  EXPECT_THROW(comm.exchange(std::vector<std::vector<std::byte>>(comm.size() + 1)), std::invalid_argument);
}

TEST(Communicator, MinMaxAndSumOverRanks) {
  Communicator comm;
  const int n = comm.size();
  const std::int64_t big = std::int64_t{1} << 40;  // beyond 32 bits
  EXPECT_EQ(comm.min(comm.rank() + 0.5), 0.5);
  EXPECT_EQ(comm.max(comm.rank() + 0.5), n - 0.5);
  EXPECT_EQ(comm.min(-1.0 * comm.rank()), -(n - 1.0));
  EXPECT_EQ(comm.sum(big + comm.rank() + 1), n * big + n * (n + 1) / 2);
  comm.barrier();
}

TEST(Communicator, AllgatherGivesEveryRankEveryBufferInRankOrder) {
  Communicator comm;
  // Rank r sends r copies of r: rank 0's buffer is empty.
  const auto all = comm.allgather(test_support::to_bytes(std::vector<int>(comm.rank(), comm.rank())));
  ASSERT_EQ(all.size(), static_cast<std::size_t>(comm.size()));
  for (int r = 0; r < comm.size(); ++r)
    EXPECT_EQ(test_support::from_bytes<int>(all[r]), std::vector<int>(r, r));
}

TEST(Communicator, GatherToRootConcatenatesInRankOrder) {
  Communicator comm;
  const auto gathered =
      comm.gather_to_root(test_support::to_bytes(std::vector<int>(comm.rank() + 1, comm.rank())));
  std::vector<int> expected;
  if (comm.rank() == 0)
    for (int r = 0; r < comm.size(); ++r) expected.insert(expected.end(), r + 1, r);
  EXPECT_EQ(test_support::from_bytes<int>(gathered), expected);
}

TEST(Communicator, OneRankWithoutMpiIsTheIdentity) {
  if (MpiSession::active()) GTEST_SKIP() << "started by mpirun";
  Communicator comm;
  EXPECT_EQ(comm.rank(), 0);
  EXPECT_EQ(comm.size(), 1);
  const std::vector<std::byte> bytes = message(0, 1);
  EXPECT_EQ(comm.exchange({bytes}), std::vector<std::vector<std::byte>>{bytes});
  EXPECT_EQ(comm.allgather(bytes), std::vector<std::vector<std::byte>>{bytes});
  EXPECT_EQ(comm.gather_to_root(bytes), bytes);
  EXPECT_EQ(comm.min(2.5), 2.5);
  EXPECT_EQ(comm.sum(-7), -7);
  comm.barrier();
}

TEST(Communicator, AbortNamesTheRank) {
  if (MpiSession::active()) GTEST_SKIP() << "would end the whole run";
  EXPECT_EXIT(Communicator().abort(3, "flaw table missing"), testing::ExitedWithCode(3),
              "rank 0: flaw table missing");
}
